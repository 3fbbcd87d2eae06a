#include "common/hosted/deployment_profile.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/hosted/input_error.hpp"
#include "common/hosted/input_file.hpp"

namespace fopid::hosted {

namespace {

using nlohmann::json;

[[noreturn]] void fail(const std::string& field, const std::string& what) { throw InputError(field, field + " " + what); }

double finite_number(const json& v, const std::string& field) {
  if (!v.is_number()) fail(field, "must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) fail(field, "must be finite");
  return x;
}

int whole_number(const json& v, const std::string& field) {
  if (!v.is_number_integer()) fail(field, "must be a whole number");
  const auto x = v.get<std::int64_t>();
  if (x < std::numeric_limits<int>::min() || x > std::numeric_limits<int>::max()) fail(field, "is out of range");
  return static_cast<int>(x);
}

std::string one_of(const json& v, const std::string& field, const std::vector<std::string>& allowed) {
  if (v.is_string()) {
    const auto s = v.get<std::string>();
    if (std::find(allowed.begin(), allowed.end(), s) != allowed.end()) return s;
  }
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(field, "must be one of " + list);
}

void increasing_pair(const json& v, const std::string& field, double& lo, double& hi) {
  if (!v.is_array() || v.size() != 2) fail(field, "must be a pair [LOW, HIGH]");
  lo = finite_number(v[0], field + "[0]");
  hi = finite_number(v[1], field + "[1]");
  if (!(lo < hi)) fail(field, "must be increasing (LOW < HIGH)");
}

}  // namespace

bool DeploymentProfile::operator==(const DeploymentProfile& o) const { return to_json(*this) == to_json(o); }

const std::vector<std::string>& profile_keys() {
  static const std::vector<std::string> keys{"ts_s",          "realization",   "method",
                                             "prewarp_rad_s", "order",         "band_rad_s",
                                             "rolloff_rad_s", "delay_samples", "limits_pu",
                                             "error_full_scale_pu", "command_full_scale_pu", "derivative"};
  return keys;
}

json to_json(const DeploymentProfile& p) {
  json j = json::object();
  j["ts_s"] = p.ts_s;
  j["realization"] = p.realization;
  j["method"] = p.method;
  j["prewarp_rad_s"] = p.prewarp_rad_s;
  j["order"] = p.order;
  j["band_rad_s"] = {p.band_wb_rad_s, p.band_wh_rad_s};
  j["rolloff_rad_s"] = p.rolloff_rad_s;
  j["delay_samples"] = p.delay_samples;
  j["limits_pu"] = {p.limit_min_pu, p.limit_max_pu};
  j["error_full_scale_pu"] = p.error_full_scale_pu;
  j["command_full_scale_pu"] = p.command_full_scale_pu;
  j["derivative"] = p.derivative;
  return j;
}

std::string one_line(const DeploymentProfile& p) {
  nlohmann::ordered_json j;
  const json u = to_json(p);
  for (const auto& k : profile_keys()) j[k] = u.at(k);
  return j.dump();
}

std::string profile_file_text(const DeploymentProfile& p) {
  nlohmann::ordered_json j;
  const json u = to_json(p);
  for (const auto& k : profile_keys()) j[k] = u.at(k);
  return j.dump(2) + "\n";
}

DeploymentProfile profile_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) fail(where, "must be a JSON object");
  DeploymentProfile p;
  for (const auto& [key, v] : j.items()) {
    const std::string f = where + "." + key;
    if (key == "ts_s") {
      p.ts_s = finite_number(v, f);
    } else if (key == "realization") {
      p.realization = one_of(v, f, {"float32", "q31", "float64"});
    } else if (key == "method") {
      p.method = one_of(v, f, {"tustin", "matched"});
    } else if (key == "prewarp_rad_s") {
      p.prewarp_rad_s = finite_number(v, f);
    } else if (key == "order") {
      p.order = whole_number(v, f);
    } else if (key == "band_rad_s") {
      increasing_pair(v, f, p.band_wb_rad_s, p.band_wh_rad_s);
    } else if (key == "rolloff_rad_s") {
      p.rolloff_rad_s = finite_number(v, f);
    } else if (key == "delay_samples") {
      p.delay_samples = whole_number(v, f);
    } else if (key == "limits_pu") {
      increasing_pair(v, f, p.limit_min_pu, p.limit_max_pu);
    } else if (key == "error_full_scale_pu") {
      p.error_full_scale_pu = finite_number(v, f);
    } else if (key == "command_full_scale_pu") {
      p.command_full_scale_pu = finite_number(v, f);
    } else if (key == "derivative") {
      p.derivative = one_of(v, f, {"error", "measurement"});
    } else {
      std::string list;
      for (const auto& k : profile_keys()) list += (list.empty() ? "" : ", ") + k;
      fail(f, "is not a profile key (expected " + list + ")");
    }
  }
  return p;
}

DeploymentProfile read_profile_file(const std::string& path) {
  const json j = parse_json_input(read_input_file(path, "profile", "profile file"), path, "profile");
  try {
    return profile_from_json(j);
  } catch (const InputError& e) {
    throw InputError(e.field(), path + ": " + e.what());
  }
}

std::vector<std::string> profile_differences(const DeploymentProfile& a, const DeploymentProfile& b) {
  const json ja = to_json(a), jb = to_json(b);
  std::vector<std::string> out;
  for (const auto& k : profile_keys()) {
    if (ja.at(k) != jb.at(k)) out.push_back(k);
  }
  return out;
}

bool profile_from_comment_line(const std::string& line, DeploymentProfile& out) {
  const std::string prefix = kProfileCommentPrefix;
  if (line.compare(0, prefix.size(), prefix) != 0) return false;
  std::string body = line.substr(prefix.size());
  while (!body.empty() && (body.back() == '\r' || body.back() == ' ')) body.pop_back();
  out = profile_from_json(parse_json_input(body, "the recorded profile", "profile"));
  return true;
}

}  // namespace fopid::hosted
