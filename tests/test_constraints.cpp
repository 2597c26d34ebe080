// The run-time reader of constraints/ (`--constraints DIR`) against the headers the build
// generated from the same files, and its refusals.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "host/constraints.h"
#include "reference/error.h"

namespace erp::host {
namespace {

std::string source_file(const std::string& name) {
  std::ifstream file(std::string(ERP_SOURCE_DIR) + "/constraints/" + name);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

TEST(Constraints, TheRepositoryFilesReadAsTheBuildDefaults) {
  const Constraints c = read_constraints(std::string(ERP_SOURCE_DIR) + "/constraints");
  for (const hw::FormatField& f : hw::kFormatFields) {
    EXPECT_EQ(c.formats.*f.member, hw::kDefaultFormats.*f.member) << f.name;
  }
  for (const hw::PipelineParamsField& f : hw::kPipelineParamsFields) {
    EXPECT_EQ(c.pipeline.*f.member, hw::kDefaultPipeline.*f.member) << f.name;
    EXPECT_LE(f.min, hw::kDefaultPipeline.*f.member) << f.name;
    EXPECT_GE(f.max, hw::kDefaultPipeline.*f.member) << f.name;
  }
}

// `text` with the first occurrence of `from` replaced by `to`.
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

void expect_refused(const std::string& text, bool formats, const std::string& words) {
  try {
    if (formats) {
      parse_formats(text, "f.json");
    } else {
      parse_pipeline(text, "p.json");
    }
    ADD_FAILURE() << "accepted; expected an error naming '" << words << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(Constraints, BadFilesAreRefusedByName) {
  const std::string formats = source_file("formats.json"), pipeline = source_file("pipeline.json");
  ASSERT_FALSE(formats.empty());
  ASSERT_FALSE(pipeline.empty());
  expect_refused("{", true, "not valid JSON");
  expect_refused("[1, 2]", true, "no \"formats\" object");
  expect_refused(edited(formats, "\"voxel_bits\"", "\"voxel_bitz\""), true,
                 "voxel_bits is missing");
  expect_refused(edited(formats, "\"default\": 12", "\"default\": 12.5"), true, "whole number");
  expect_refused(edited(formats, "\"default\": 16", "\"default\": 99"), true, "rsqrt_bits = 99");
  expect_refused(edited(formats, "\"default\": 12", "\"default\": \"12\""), true, "numeric");
  expect_refused(edited(pipeline, "\"value\": 200", "\"value\": -5"), false, "clock_mhz = -5");
  expect_refused(edited(pipeline, "\"value\": 8,", "\"value\": 8.5,"), false,
                 "pes = 8.5 is not a whole number");
  expect_refused("{\"parameters\": {}}", false, "is missing");
}

}  // namespace
}  // namespace erp::host
