#include "host/realize/emit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <regex>

#include "common/hosted/coeff_file.hpp"
#include "common/hosted/coeff_file_writer.hpp"
#include "common/runtime/table.hpp"
#include "host/design/enum_names.hpp"
#include "host/design/input_error.hpp"

namespace fopid::realize {
namespace {

namespace rt = runtime;

std::string f32_literal(double v) {
  std::string s = fmt::format("{:.9g}", static_cast<float>(v));
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s + "f";
}

std::string f64_literal(double v) {
  std::string s = fmt::format("{:.17g}", v);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string i32_literal(std::int32_t v) {
  if (v == INT32_MIN) return "(-2147483647 - 1)";
  return std::to_string(v);
}

// The runtime's type of each realisation, as the header names it.
constexpr design::EnumNames<Realization, 3> kRuntimeTypes{{{{Realization::float32, "::fopid::runtime::Float32"},
                                                            {Realization::q31, "::fopid::runtime::Q31"},
                                                            {Realization::float64, "::fopid::runtime::Float64"}}}};

const char* realization_type(Realization r) { return kRuntimeTypes.name(r); }

// Inside a C++ string literal: quotes and backslashes escaped, every byte that is not printable
// ASCII as an octal escape (a CR or a NUL must not end the literal or the line).
std::string escape_c(const std::string& s) {
  std::string o;
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      o += '\\';
      o += ch;
    } else if (ch == '\n') {
      o += "\\n";
    } else if (u < 0x20 || u >= 0x7f) {
      o += fmt::format("\\{:03o}", u);
    } else {
      o += ch;
    }
  }
  return o;
}

// Inside a // comment: one line of printable ASCII (a CR or LF would end the comment and put
// the rest of the text into the code; a trailing backslash would splice the next line in).
std::string comment_text(const std::string& s) {
  std::string o;
  for (const char ch : s) {
    const auto u = static_cast<unsigned char>(ch);
    o += (u < 0x20 || u >= 0x7f || ch == '\\') ? '?' : ch;
  }
  return o;
}

// The table the coefficient file describes; its checksum is the header's.
template <class R>
hosted::CoeffTable<R> coeff_table(const EmitOptions& opt, const std::vector<EmitItem>& items,
                                  rt::Design<R> (*to_runtime)(const QuantizedDesign&)) {
  const auto& q0 = items.front().quantized;
  hosted::CoeffTable<R> t{.name = opt.name, .ts_s = q0.ts_s, .error_full_scale = q0.scaling.error_full_scale,
                          .command_full_scale = q0.scaling.command_full_scale, .designs = {}};
  for (const auto& it : items) {
    const auto& q = it.quantized;
    t.designs.push_back({.label = it.label, .out_min_pu = q.limits.out_min, .out_max_pu = q.limits.out_max,
                         .stored = to_runtime(q)});
  }
  return t;
}

// f(coeff_table<R>(...)) for the realisation of the header.
template <class F>
auto with_coeff_table(const EmitOptions& opt, const std::vector<EmitItem>& items, F f) {
  switch (opt.realization) {
    case Realization::q31: return f(coeff_table<rt::Q31>(opt, items, to_runtime_q31));
    case Realization::float64: return f(coeff_table<rt::Float64>(opt, items, to_runtime_f64));
    case Realization::float32: break;
  }
  return f(coeff_table<rt::Float32>(opt, items, to_runtime_f32));
}

std::string gain_literal(const StoredGain& g, Realization r) {
  if (r == Realization::float32) return f32_literal(g.value);
  if (r == Realization::float64) return f64_literal(g.value);
  return fmt::format("{{{}, {}}}", i32_literal(g.q), g.exp);
}

std::string section_literal(const StoredSection& s, Realization r) {
  if (r == Realization::float32) return fmt::format("{{{}, {}}}", f32_literal(s.dp), f32_literal(s.c));
  if (r == Realization::float64) return fmt::format("{{{}, {}}}", f64_literal(s.dp), f64_literal(s.c));
  return fmt::format("{{{}, {}, {}, {}}}", i32_literal(s.dp_q), s.dp_sh, i32_literal(s.c_q), s.c_exp);
}

std::string limit_literal(const QuantizedDesign& q, bool max) {
  const double v = max ? q.limits.out_max : q.limits.out_min;
  if (q.realization == Realization::float32) return f32_literal(v);
  if (q.realization == Realization::float64) return f64_literal(v);
  return i32_literal(max ? q.out_max_q : q.out_min_q);
}

void check_items(const EmitOptions& opt, const std::vector<EmitItem>& items) {
  if (items.empty()) throw design::InputError("no design to emit");
  validate_name(opt.name);
  const auto& q0 = items.front().quantized;
  for (const auto& it : items) {
    if (it.quantized.realization != opt.realization || it.quantized.ts_s != q0.ts_s ||
        it.quantized.scaling.error_full_scale != q0.scaling.error_full_scale ||
        it.quantized.scaling.command_full_scale != q0.scaling.command_full_scale) {
      throw design::InputError("all designs of one header must share Ts, realisation and full scales");
    }
  }
}

}  // namespace

bool is_valid_identifier(const std::string& name) {
  // Every C++20 keyword and alternative token (a namespace cannot take one), `main` (a namespace
  // main at global scope is ill-formed) and the macros of the headers an emitted header includes
  // (<cstddef>, <cstdint>), which would replace the name before the compiler sees it.
  static const std::array<const char*, 98> reserved = {
      "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
      "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
      "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default",
      "delete", "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false",
      "float", "for", "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new",
      "noexcept", "not", "not_eq", "nullptr", "operator", "or", "or_eq", "private", "protected", "public",
      "register", "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static",
      "static_assert", "static_cast", "struct", "switch", "template", "this", "thread_local", "throw", "true",
      "try", "typedef", "typeid", "typename", "union", "unsigned", "using", "virtual", "void", "volatile",
      "wchar_t", "while", "xor", "xor_eq", "main", "NULL", "offsetof", "SIZE_MAX", "PTRDIFF_MIN",
      "PTRDIFF_MAX"};
  if (name.empty() || name.size() > 64) return false;
  if (!(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
  for (char ch : name) {
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_')) return false;
  }
  if (name.find("__") != std::string::npos || (name[0] == '_' && name.size() > 1 && std::isupper(static_cast<unsigned char>(name[1])))) {
    return false;  // reserved identifiers
  }
  // <cstdint>'s limit and constant macros: INT8_MAX, UINT_LEAST16_MIN, INTMAX_C, SIG_ATOMIC_MAX, ...
  static const std::regex stdint_macro("(U?INT(8|16|32|64|_LEAST(8|16|32|64)|_FAST(8|16|32|64)|PTR|MAX)?|"
                                       "SIG_ATOMIC|WCHAR|WINT)_(MAX|MIN|C)|U?INTMAX_C|U?INT(8|16|32|64)_C");
  if (std::regex_match(name, stdint_macro)) return false;
  return std::none_of(reserved.begin(), reserved.end(), [&](const char* k) { return name == k; });
}

void validate_name(const std::string& name) {
  if (!is_valid_identifier(name)) throw design::InputError("name", "`name` '" + name + "' is not a valid C++ identifier");
}

std::uint32_t table_checksum(const EmitOptions& opt, const std::vector<EmitItem>& items) {
  check_items(opt, items);
  return with_coeff_table(opt, items, [](const auto& t) { return hosted::coeff_checksum(t); });
}

std::string header_text(const EmitOptions& opt, const std::vector<EmitItem>& items) {
  const std::uint32_t sum = table_checksum(opt, items);
  const auto& q0 = items.front().quantized;
  const Realization r = opt.realization;
  std::string h;
  h += "#pragma once\n";
  h += fmt::format("// Generated by fopid-tune {} (emit). Do not edit: the checksum is verified at compile time.\n",
                   opt.tool_version);
  h += fmt::format("// Realisation {}, Ts = {} s, {} design(s); see {}.json for the design, margins and accuracy.\n",
                   to_string(r), f64_literal(q0.ts_s), items.size(), opt.name);
  if (!opt.profile.is_null()) h += "// Deployment profile: " + comment_text(opt.profile.dump()) + "\n";
  for (const auto& w : opt.warnings) h += "// WARNING: " + comment_text(w) + "\n";
  h += "#include \"common/runtime/table.hpp\"\n\n";
  h += fmt::format("namespace {} {{\n\n", opt.name);
  h += fmt::format("inline constexpr ::fopid::runtime::Table<{}, {}> table = {{\n", realization_type(r), items.size());
  h += fmt::format("    ::fopid::runtime::kFormatVersion, {}::id, {}, {}, {}, {}u,\n", realization_type(r),
                   f32_literal(q0.ts_s), f32_literal(q0.scaling.error_full_scale),
                   f32_literal(q0.scaling.command_full_scale), items.size());
  h += "    {\n";
  for (const auto& it : items) {
    const auto& q = it.quantized;
    h += fmt::format("        // [{}] {}\n", &it - items.data(), comment_text(it.label));
    h += fmt::format("        {{{}u,\n         {{\n", q.branches.size());
    for (const auto& b : q.branches) {
      std::vector<std::string> secs;
      for (const auto& s : b.stored) {
        if (!s.integrator) secs.push_back(section_literal(s, r));
      }
      h += fmt::format("             {{::fopid::runtime::BranchKind::{}, {}, {}u,\n              {{", hosted::branch_kind_name(b.kind),
                       gain_literal(b.stored_gain, r), secs.size());
      for (std::size_t k = 0; k < secs.size(); ++k) {
        h += (k == 0 ? "" : ",\n               ") + secs[k];
      }
      h += "}},\n";
    }
    h += fmt::format("         }},\n         {}, {}}},\n", limit_literal(q, false), limit_literal(q, true));
  }
  h += "    },\n";
  h += fmt::format("    0x{:08x}u}};\n\n", sum);
  h += "static_assert(::fopid::runtime::validate(table) == ::fopid::runtime::TableStatus::ok,\n";
  h += "              \"emitted controller table failed validation (edited or corrupted?)\");\n\n";
  h += fmt::format("inline constexpr const char* kLabels[{}] = {{", items.size());
  for (std::size_t k = 0; k < items.size(); ++k) h += (k ? ", \"" : "\"") + escape_c(items[k].label) + "\"";
  h += "};\n";
  std::string warn;
  for (const auto& w : opt.warnings) warn += (warn.empty() ? "" : "; ") + w;
  h += fmt::format("inline constexpr const char* kWarning = \"{}\";  // empty when emit had nothing to warn about\n",
                   escape_c(warn));
  h += fmt::format("\n}}  // namespace {}\n", opt.name);
  return h;
}

nlohmann::json json_document(const EmitOptions& opt, const std::vector<EmitItem>& items) {
  using nlohmann::json;
  check_items(opt, items);
  json doc = with_coeff_table(opt, items, [](const auto& t) { return hosted::coeff_json(t); });
  doc["tool"] = "fopid-tune";
  doc["tool_version"] = opt.tool_version;
  doc["transfer_function"] =
      "C(z) = sum over branches of gain * product of sections num(z^-1)/den(z^-1); coefficients in ascending powers of z^-1";
  doc["warnings"] = opt.warnings;
  if (!opt.profile.is_null()) doc["profile"] = opt.profile;
  // Beside the stored coefficients: what the design was, and what its stored values realise.
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto& it = items[i];
    json& d = doc["designs"][i];
    d["index"] = i;
    d["design"] = it.design;
    d["margins"] = it.margins;
    d["accuracy"] = it.accuracy;
    if (!it.noise_gain.is_null()) d["noise_gain"] = it.noise_gain;
    const DiscreteController eff = effective(it.quantized);
    for (std::size_t b = 0; b < it.quantized.branches.size(); ++b) {
      json& jb = d["branches"][b];
      jb["name"] = it.quantized.branches[b].name;
      jb["gain"] = eff.branches[b].gain;
      // The file lists the sections as they are stored, the integrator last, as discretize() does.
      for (std::size_t s = 0; s < eff.branches[b].sections.size(); ++s) {
        const NumDen nd = num_den(eff.branches[b].sections[s]);
        jb["sections"][s]["num"] = nd.num;
        jb["sections"][s]["den"] = nd.den;
      }
    }
  }
  return doc;
}

}  // namespace fopid::realize
