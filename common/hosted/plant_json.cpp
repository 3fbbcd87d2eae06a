#include "common/hosted/plant_json.hpp"
#include "common/hosted/text_file.hpp"

#include <array>
#include <fstream>
#include <sstream>

namespace fopid::hosted {

namespace {

using nlohmann::json;
using model::AvrPlantParams;
using model::FirstOrderBlock;

struct BlockRef {
  const char* name;
  FirstOrderBlock AvrPlantParams::*member;
};
constexpr std::array<BlockRef, 4> kBlocks{{{"amplifier", &AvrPlantParams::amplifier},
                                           {"exciter", &AvrPlantParams::exciter},
                                           {"generator", &AvrPlantParams::generator},
                                           {"sensor", &AvrPlantParams::sensor}}};

[[noreturn]] void fail(const std::string& field, const std::string& what) { throw InputError(field, field + " " + what); }

void parse_block(const json& j, FirstOrderBlock& b, const std::string& where) {
  if (!j.is_object()) fail(where, "must be an object with \"gain\" and \"tau_s\"");
  for (const auto& [key, value] : j.items()) {
    double* target = key == "gain" ? &b.gain : key == "tau_s" ? &b.tau_s : nullptr;
    if (target == nullptr) fail(where + "." + key, "is not a known field (expected gain, tau_s)");
    if (!value.is_number()) fail(where + "." + key, "must be a number");
    *target = value.get<double>();
  }
}

}  // namespace

AvrPlantParams plant_from_json(const json& j, const AvrPlantParams& base, const std::string& where) {
  if (!j.is_object()) fail(where, "must be a JSON object");
  AvrPlantParams p = base;
  for (const auto& [key, value] : j.items()) {
    FirstOrderBlock* block = nullptr;
    for (const auto& b : kBlocks) {
      if (key == b.name) block = &(p.*b.member);
    }
    if (block == nullptr) fail(where + "." + key, "is not a plant block (expected amplifier, exciter, generator, sensor)");
    parse_block(value, *block, where + "." + key);
  }
  if (const char* bad = model::first_invalid_field(p)) fail(where + "." + bad, "must be finite and positive");
  return p;
}

AvrPlantParams plant_from_json(const json& j, const std::string& where) { return plant_from_json(j, AvrPlantParams{}, where); }

AvrPlantParams load_plant(const std::filesystem::path& file) {
  const auto text = read_text_file(file);
  if (!text) throw InputError("cannot read plant file '" + file.string() + "'");
  json j;
  try {
    j = json::parse(*text);
  } catch (const json::parse_error& e) {
    throw InputError("plant file '" + file.string() + "' is not valid JSON: " + e.what());
  }
  try {
    return plant_from_json(j);
  } catch (const InputError& e) {
    throw InputError(e.field(), file.string() + ": " + e.what());
  }
}

json plant_to_json(const AvrPlantParams& p) {
  json j = json::object();
  for (const auto& b : kBlocks) {
    const FirstOrderBlock& blk = p.*b.member;
    j[b.name] = {{"gain", blk.gain}, {"tau_s", blk.tau_s}};
  }
  return j;
}

std::string plant_to_text(const AvrPlantParams& p) { return plant_to_json(p).dump(2) + "\n"; }

}  // namespace fopid::hosted
