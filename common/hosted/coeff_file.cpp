#include "common/hosted/coeff_file.hpp"
#include "common/hosted/text_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <utility>

namespace fopid::hosted {

namespace rt = fopid::runtime;
using nlohmann::json;

namespace {

struct Ctx {
  const std::string& origin;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw CoeffError(where, origin + ": " + where + ": " + what);
  }
  const json& at(const json& j, const std::string& key, const std::string& where) const {
    if (!j.is_object() || !j.contains(key)) fail(where + (where.empty() ? "" : ".") + key, "missing");
    return j.at(key);
  }
  float number(const json& j, const std::string& where) const {
    if (!j.is_number()) fail(where, "not a number");
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(where, "not finite");
    return static_cast<float>(v);
  }
  std::int64_t integer(const json& j, const std::string& where, std::int64_t lo, std::int64_t hi) const {
    if (!j.is_number_integer()) fail(where, "not an integer");
    const auto v = j.get<std::int64_t>();
    if (v < lo || v > hi) fail(where, "out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  std::string text(const json& j, const std::string& where) const {
    if (!j.is_string()) fail(where, "not a string");
    return j.get<std::string>();
  }
};

rt::BranchKind kind_of(const Ctx& c, const json& j, const std::string& where) {
  const std::string k = c.text(j, where);
  for (const auto kind : {rt::BranchKind::proportional, rt::BranchKind::integral, rt::BranchKind::derivative}) {
    if (k == branch_kind_name(kind)) return kind;
  }
  c.fail(where, "unknown branch kind '" + k + "'");
}

void read_gain(const Ctx& c, const json& j, const std::string& w, float& g) { g = c.number(j, w); }
void read_gain(const Ctx& c, const json& j, const std::string& w, rt::Q31::Gain& g) {
  g.q = static_cast<std::int32_t>(c.integer(c.at(j, "q", w), w + ".q", INT32_MIN, INT32_MAX));
  g.exp = static_cast<std::int8_t>(c.integer(c.at(j, "exp", w), w + ".exp", -128, 127));
}
void read_section(const Ctx& c, const json& j, const std::string& w, rt::Float32::Section& s) {
  s.dp = c.number(c.at(j, "dp", w), w + ".dp");
  s.c = c.number(c.at(j, "c", w), w + ".c");
}
void read_section(const Ctx& c, const json& j, const std::string& w, rt::Q31::Section& s) {
  s.dp_q = static_cast<std::int32_t>(c.integer(c.at(j, "dp_q", w), w + ".dp_q", INT32_MIN, INT32_MAX));
  s.dp_sh = static_cast<std::int8_t>(c.integer(c.at(j, "dp_sh", w), w + ".dp_sh", -128, 127));
  s.c_q = static_cast<std::int32_t>(c.integer(c.at(j, "c_q", w), w + ".c_q", INT32_MIN, INT32_MAX));
  s.c_exp = static_cast<std::int8_t>(c.integer(c.at(j, "c_exp", w), w + ".c_exp", -128, 127));
}
void read_limits(const Ctx& c, const json& d, const std::string& w, rt::Design<rt::Float32>& out) {
  const json& s = c.at(d, "saturation", w);
  out.out_min = c.number(c.at(s, "out_min", w + ".saturation"), w + ".saturation.out_min");
  out.out_max = c.number(c.at(s, "out_max", w + ".saturation"), w + ".saturation.out_max");
}
void read_limits(const Ctx& c, const json& d, const std::string& w, rt::Design<rt::Q31>& out) {
  const json& s = c.at(d, "saturation_q31", w);
  out.out_min = static_cast<std::int32_t>(c.integer(c.at(s, "out_min", w + ".saturation_q31"),
                                                    w + ".saturation_q31.out_min", INT32_MIN, INT32_MAX));
  out.out_max = static_cast<std::int32_t>(c.integer(c.at(s, "out_max", w + ".saturation_q31"),
                                                    w + ".saturation_q31.out_max", INT32_MIN, INT32_MAX));
}

template <class R>
rt::Design<R> read_design(const Ctx& c, const json& d, const std::string& w) {
  rt::Design<R> out{};
  read_limits(c, d, w, out);
  const json& branches = c.at(d, "branches", w);
  if (!branches.is_array() || branches.empty() || branches.size() > rt::kMaxBranches) {
    c.fail(w + ".branches", "must be an array of 1.." + std::to_string(rt::kMaxBranches) + " branches");
  }
  out.n_branches = static_cast<std::uint32_t>(branches.size());
  for (std::size_t b = 0; b < branches.size(); ++b) {
    const std::string wb = w + ".branches[" + std::to_string(b) + "]";
    rt::Branch<R>& br = out.branches[b];
    br.kind = kind_of(c, c.at(branches[b], "kind", wb), wb + ".kind");
    read_gain(c, c.at(branches[b], "stored_gain", wb), wb + ".stored_gain", br.gain);
    const json& secs = c.at(branches[b], "sections", wb);
    if (!secs.is_array()) c.fail(wb + ".sections", "not an array");
    std::uint32_t n = 0;
    for (std::size_t s = 0; s < secs.size(); ++s) {
      const std::string ws = wb + ".sections[" + std::to_string(s) + "]";
      const std::string type = c.text(c.at(secs[s], "type", ws), ws + ".type");
      if (type == "integrator") {
        if (br.kind != rt::BranchKind::integral) c.fail(ws, "an integrator section outside an integral branch");
        continue;
      }
      if (type != "delta") c.fail(ws + ".type", "unknown section type '" + type + "'");
      if (n >= rt::kMaxSections) c.fail(ws, "more than " + std::to_string(rt::kMaxSections) + " sections");
      read_section(c, c.at(secs[s], "stored", ws), ws + ".stored", br.sections[n]);
      ++n;
    }
    br.n_sections = n;
  }
  return out;
}

// runtime::validate needs the design count at compile time: dispatch over 1..16.
template <class R, std::size_t N>
rt::TableStatus validate_as(const CoeffFile& f, const std::vector<rt::Design<R>>& designs) {
  auto t = std::make_unique<rt::Table<R, N>>();
  t->format = rt::kFormatVersion;
  t->realization = R::id;
  t->ts_s = f.ts_s;
  t->error_full_scale = f.error_full_scale;
  t->command_full_scale = f.command_full_scale;
  t->n_designs = static_cast<std::uint32_t>(N);
  for (std::size_t i = 0; i < N; ++i) t->designs[i] = designs[i];
  t->checksum = f.checksum;
  return rt::validate(*t);
}

template <class R, std::size_t... I>
rt::TableStatus validate_dispatch(const CoeffFile& f, const std::vector<rt::Design<R>>& d, std::index_sequence<I...>) {
  rt::TableStatus st = rt::TableStatus::bad_design_count;
  ((d.size() == I + 1 ? (st = validate_as<R, I + 1>(f, d), true) : false) || ...);
  return st;
}

}  // namespace

CoeffFile parse_coeff_json(const std::string& text, const std::string& origin) {
  const Ctx c{origin};
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    throw CoeffError(origin + ": not valid JSON: " + e.what());
  }
  CoeffFile f;
  f.path = origin;
  if (doc.contains("name") && doc["name"].is_string()) f.name = doc["name"].get<std::string>();
  const auto version = c.integer(c.at(doc, "format_version", ""), "format_version", 0, 1000000);
  if (version != static_cast<std::int64_t>(rt::kFormatVersion)) {
    c.fail("format_version", std::to_string(version) + " is not the supported " + std::to_string(rt::kFormatVersion));
  }
  f.realization = c.text(c.at(doc, "realization", ""), "realization");
  if (f.realization != "float32" && f.realization != "q31") {
    c.fail("realization", "'" + f.realization + "' is not supported by fopid-ctrl (float32 or q31)");
  }
  f.ts_s = c.number(c.at(doc, "ts_s", ""), "ts_s");
  const json& fs = c.at(doc, "full_scale", "");
  f.error_full_scale = c.number(c.at(fs, "error", "full_scale"), "full_scale.error");
  f.command_full_scale = c.number(c.at(fs, "command", "full_scale"), "full_scale.command");
  const std::string sum = c.text(c.at(doc, "checksum", ""), "checksum");
  try {
    std::size_t used = 0;
    const unsigned long v = std::stoul(sum, &used, 16);
    if (used != sum.size() || v > 0xFFFFFFFFul) throw std::invalid_argument(sum);
    f.checksum = static_cast<std::uint32_t>(v);
  } catch (const std::exception&) {
    c.fail("checksum", "'" + sum + "' is not a 32-bit hexadecimal number");
  }
  const json& designs = c.at(doc, "designs", "");
  if (!designs.is_array() || designs.empty() || designs.size() > 16) c.fail("designs", "must hold 1..16 designs");
  for (std::size_t i = 0; i < designs.size(); ++i) {
    const std::string w = "designs[" + std::to_string(i) + "]";
    f.labels.push_back(designs[i].contains("label") && designs[i]["label"].is_string()
                           ? designs[i]["label"].get<std::string>() : "design " + std::to_string(i));
    const json& sat = c.at(designs[i], "saturation", w);
    f.out_min_pu.push_back(c.number(c.at(sat, "out_min", w + ".saturation"), w + ".saturation.out_min"));
    f.out_max_pu.push_back(c.number(c.at(sat, "out_max", w + ".saturation"), w + ".saturation.out_max"));
    if (f.realization == "float32") {
      f.f32.push_back(read_design<rt::Float32>(c, designs[i], w));
    } else {
      f.q31.push_back(read_design<rt::Q31>(c, designs[i], w));
    }
  }
  const rt::TableStatus st = f.realization == "float32"
                                 ? validate_dispatch<rt::Float32>(f, f.f32, std::make_index_sequence<16>{})
                                 : validate_dispatch<rt::Q31>(f, f.q31, std::make_index_sequence<16>{});
  if (st != rt::TableStatus::ok) c.fail("table", rt::to_string(st));
  return f;
}

CoeffFile load_coeff_file(const std::string& path) {
  const auto text = read_text_file(path);
  if (!text) throw CoeffError(path + ": cannot open the coefficient file");
  return parse_coeff_json(*text, path);
}

const char* branch_kind_name(runtime::BranchKind kind) {
  switch (kind) {
    case rt::BranchKind::proportional: return "proportional";
    case rt::BranchKind::integral: return "integral";
    case rt::BranchKind::derivative: return "derivative";
  }
  return "?";
}

}  // namespace fopid::hosted
