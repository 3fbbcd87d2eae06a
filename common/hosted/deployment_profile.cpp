#include "common/hosted/deployment_profile.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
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

// The file's fields by kind; kOrder is the order the file lists them in.
using P = DeploymentProfile;
struct Real {
  const char* key;
  double P::*value;
};
struct Whole {
  const char* key;
  int P::*value;
};
struct Choice {
  const char* key;
  std::string P::*value;
  std::vector<std::string> allowed;
};
struct Range {
  const char* key;
  double P::*low;
  double P::*high;
};
constexpr Real kReals[] = {{"ts_s", &P::ts_s},
                           {"prewarp_rad_s", &P::prewarp_rad_s},
                           {"rolloff_rad_s", &P::rolloff_rad_s},
                           {"error_full_scale_pu", &P::error_full_scale_pu},
                           {"command_full_scale_pu", &P::command_full_scale_pu}};
constexpr Whole kWholes[] = {{"order", &P::order}, {"delay_samples", &P::delay_samples}};
const Choice kChoices[] = {{"realization", &P::realization, {"float32", "q31", "float64"}},
                           {"method", &P::method, {"tustin", "matched"}},
                           {"derivative", &P::derivative, {"error", "measurement"}}};
constexpr Range kRanges[] = {{"band_rad_s", &P::band_wb_rad_s, &P::band_wh_rad_s},
                             {"limits_pu", &P::limit_min_pu, &P::limit_max_pu}};
constexpr const char* kOrder[] = {"ts_s",          "realization",   "method",    "prewarp_rad_s",
                                  "order",         "band_rad_s",    "rolloff_rad_s", "delay_samples",
                                  "limits_pu",     "error_full_scale_pu", "command_full_scale_pu", "derivative"};

// Reads `v` into the field named `key`; false when no field has that name.
bool read_field(const std::string& key, const json& v, const std::string& f, P& p) {
  for (const auto& r : kReals) {
    if (key == r.key) return p.*r.value = finite_number(v, f), true;
  }
  for (const auto& w : kWholes) {
    if (key == w.key) return p.*w.value = whole_number(v, f), true;
  }
  for (const auto& c : kChoices) {
    if (key == c.key) return p.*c.value = one_of(v, f, c.allowed), true;
  }
  for (const auto& r : kRanges) {
    if (key == r.key) return increasing_pair(v, f, p.*r.low, p.*r.high), true;
  }
  return false;
}

json field_value(const std::string& key, const P& p) {
  for (const auto& r : kReals) {
    if (key == r.key) return p.*r.value;
  }
  for (const auto& w : kWholes) {
    if (key == w.key) return p.*w.value;
  }
  for (const auto& c : kChoices) {
    if (key == c.key) return p.*c.value;
  }
  for (const auto& r : kRanges) {
    if (key == r.key) return json::array({p.*r.low, p.*r.high});
  }
  return nullptr;
}

nlohmann::ordered_json ordered(const DeploymentProfile& p) {
  nlohmann::ordered_json j;
  for (const char* k : kOrder) j[k] = field_value(k, p);
  return j;
}

}  // namespace

bool DeploymentProfile::operator==(const DeploymentProfile& o) const { return to_json(*this) == to_json(o); }

const std::vector<std::string>& profile_keys() {
  static const std::vector<std::string> keys = [] {
    return std::vector<std::string>(std::begin(kOrder), std::end(kOrder));
  }();
  return keys;
}

json to_json(const DeploymentProfile& p) {
  json j = json::object();
  for (const char* k : kOrder) j[k] = field_value(k, p);
  return j;
}

std::string one_line(const DeploymentProfile& p) { return ordered(p).dump(); }

std::string profile_file_text(const DeploymentProfile& p) { return ordered(p).dump(2) + "\n"; }

DeploymentProfile profile_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) fail(where, "must be a JSON object");
  DeploymentProfile p;
  for (const auto& [key, v] : j.items()) {
    if (!read_field(key, v, where + "." + key, p)) {
      std::string list;
      for (const char* k : kOrder) list += (list.empty() ? "" : ", ") + std::string(k);
      fail(where + "." + key, "is not a profile key (expected " + list + ")");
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
