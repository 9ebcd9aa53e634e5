#include "sim/recording/survey_stops.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/input_error.h"

namespace millimap {
namespace {

using ::testing::HasSubstr;

TEST(SurveyStops, RoundTripsExactly) {
  const std::vector<SurveyStopRecord> stops = {
      {SemanticClass::kDoor, "hollow_wood_door_d2", 14.712562404737952, 17.71256240473795},
      {SemanticClass::kOther, "fridge", 31.3, 34.3}};
  const std::vector<SurveyStopRecord> back =
      ParseSurveyStops(FormatSurveyStops(stops), "stops.csv");
  ASSERT_EQ(back.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(back[i].label, stops[i].label);
    EXPECT_EQ(back[i].construction, stops[i].construction);
    EXPECT_EQ(back[i].dwell_start_s, stops[i].dwell_start_s);
    EXPECT_EQ(back[i].dwell_end_s, stops[i].dwell_end_s);
  }
}

TEST(SurveyStops, BadLinesNameTheFileAndLine) {
  const std::string header = "stop,label,construction,dwell_start_s,dwell_end_s\n";
  const auto error = [](const std::string& text) {
    return testing::InputErrorOf([&] { ParseSurveyStops(text, "s.csv"); });
  };
  EXPECT_THAT(error("stop,label\n"), HasSubstr("s.csv:1: expected the header"));
  EXPECT_THAT(error(header + "0,wall,stud_wall,1\n"), HasSubstr("s.csv:2: expected 5"));
  EXPECT_THAT(error(header + "0,sofa,x,1,2\n"), HasSubstr("unknown class 'sofa'"));
  EXPECT_THAT(error(header + "0,wall,x,1,a\n"), HasSubstr("dwell's start and end"));
  EXPECT_THAT(error(header + "0,wall,x,2,1\n"), HasSubstr("ends before it starts"));
  EXPECT_TRUE(ReadSurveyStops("/nonexistent_run_dir").empty());
}

}  // namespace
}  // namespace millimap
