// The plant file: defaults for what is left out, and errors that carry the dotted field.
#include "common/hosted/plant_json.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

using fopid::hosted::InputError;
using fopid::hosted::plant_from_json;
using fopid::model::AvrPlantParams;

std::string error_of(const char* text, std::string* field = nullptr) {
  try {
    plant_from_json(nlohmann::json::parse(text));
  } catch (const InputError& e) {
    if (field != nullptr) *field = e.field();
    return e.what();
  }
  return "";
}

TEST(PlantJson, MissingBlocksKeepPaperDefaults) {
  const AvrPlantParams p = plant_from_json(nlohmann::json::parse(R"({"generator": {"tau_s": 2.0}})"));
  EXPECT_EQ(p.generator.tau_s, 2.0);
  EXPECT_EQ(p.generator.gain, 1.0);
  EXPECT_EQ(p.amplifier.gain, 10.0);
  EXPECT_EQ(p.sensor.tau_s, 0.01);
}

TEST(PlantJson, ErrorsNameTheField) {
  std::string field;
  EXPECT_NE(error_of(R"({"exciter": {"tau_s": -1}})", &field).find("plant.exciter.tau_s"), std::string::npos);
  EXPECT_EQ(field, "plant.exciter.tau_s");
  EXPECT_NE(error_of(R"({"turbine": {}})", &field).find("plant.turbine"), std::string::npos);
  EXPECT_EQ(field, "plant.turbine");
  EXPECT_NE(error_of(R"({"sensor": {"gain": "x"}})").find("plant.sensor.gain"), std::string::npos);
  EXPECT_NE(error_of(R"({"sensor": {"k": 1}})").find("plant.sensor.k"), std::string::npos);
}

TEST(PlantJson, AChangeStartsFromTheParametersInForce) {
  AvrPlantParams base;
  base.exciter.tau_s = 0.7;
  const AvrPlantParams p = plant_from_json(nlohmann::json::parse(R"({"generator": {"gain": 2}})"), base, "change");
  EXPECT_EQ(p.exciter.tau_s, 0.7);
  EXPECT_EQ(p.generator.gain, 2.0);
  try {
    plant_from_json(nlohmann::json::parse(R"({"generator": {"gain": 0}})"), base, "change");
    ADD_FAILURE() << "no error for a zero gain";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "change.generator.gain");
  }
}

TEST(PlantJson, WrittenFileReadsBack) {
  AvrPlantParams p;
  p.sensor.tau_s = 0.02;
  p.amplifier.gain = 12.5;
  const auto path = std::filesystem::temp_directory_path() / ("fopid_plant_" + std::to_string(::getpid()) + ".json");
  std::ofstream(path) << fopid::hosted::plant_to_text(p);
  const AvrPlantParams q = fopid::hosted::load_plant(path);
  std::filesystem::remove(path);
  EXPECT_EQ(q.sensor.tau_s, 0.02);
  EXPECT_EQ(q.amplifier.gain, 12.5);
  EXPECT_EQ(q.generator.tau_s, p.generator.tau_s);
}

}  // namespace
