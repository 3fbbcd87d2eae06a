#pragma once
// The AVR plant file, read and written in one place for the tuner and the plant simulator:
//   {"amplifier": {"gain": 10, "tau_s": 0.1}, "exciter": {"gain": 1, "tau_s": 0.4},
//    "generator": {"gain": 1, "tau_s": 1.0}, "sensor": {"gain": 1, "tau_s": 0.01}}
// Every key is optional: a block or field left out keeps the paper's default. An unknown key is an
// error, so that a typo cannot silently fall back to a default. Parameters and their validity rule
// live in common/model/avr_plant.hpp.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "common/hosted/input_error.hpp"
#include "common/model/avr_plant.hpp"

namespace fopid::hosted {

// Throws InputError whose field() is the dotted path below `where` ("plant.exciter.tau_s").
model::AvrPlantParams plant_from_json(const nlohmann::json& j, const std::string& where = "plant");
// The same, starting from `base` instead of the defaults (a scenario's mid-run change).
model::AvrPlantParams plant_from_json(const nlohmann::json& j, const model::AvrPlantParams& base,
                                      const std::string& where);
// Throws InputError naming the file (unreadable, not JSON) or the field.
model::AvrPlantParams load_plant(const std::filesystem::path& file);

nlohmann::json plant_to_json(const model::AvrPlantParams& plant);
std::string plant_to_text(const model::AvrPlantParams& plant);  // pretty JSON, trailing newline

}  // namespace fopid::hosted
