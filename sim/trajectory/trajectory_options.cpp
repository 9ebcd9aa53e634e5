#include "sim/trajectory/trajectory_options.h"

namespace millimap {
namespace {

// `valid`, with `prefix` before the key of the error when not.
bool Under(const std::string& prefix, bool valid, const std::string& sub_error,
           std::string* error) {
  if (!valid && error != nullptr) *error = prefix + sub_error;
  return valid;
}

}  // namespace

const FieldTable<TrajectoryConfig>& TrajectoryConfigFields() {
  using T = TrajectoryConfig;
  static const FieldTable<TrajectoryConfig> table = {
      // Checked in IsValid.
      Field("mode", &T::mode, AnyValue(), "robot, handheld or survey"),
      Field("pose_rate_hz", &T::pose_rate_hz, Above(0, "Hz"),
            "rate of poses_truth.txt and poses_odom.txt, Hz"),
  };
  return table;
}

const FieldTable<TrajectoryConfig>& TrajectorySurveyFields() {
  using T = TrajectoryConfig;
  static const FieldTable<TrajectoryConfig> table = Join<T>({
      Inline("", &T::survey, SurveyFields()),
      {Field("profile_rate_hz", &T::survey_profile_rate_hz, Above(0, "Hz"),
             "range profiles recorded per second of dwell, Hz (milliMap: 10)")},
  });
  return table;
}

bool TrajectoryConfig::IsValid(std::string* error) const {
  if (!CheckFields(TrajectoryConfigFields(), *this, error)) return false;
  if (mode != "robot" && mode != "handheld" && mode != "survey") {
    if (error != nullptr) *error = "mode: expected robot, handheld or survey, got '" + mode + "'";
    return false;
  }
  std::string e;
  return Under("robot.", robot.IsValid(&e), e, error) &&
         Under("odometry.", odometry.IsValid(&e), e, error) &&
         Under("handheld.", handheld.IsValid(&e), e, error) &&
         CheckFields(TrajectorySurveyFields(), *this, error, "survey.") &&
         Under("", survey.IsValid(&e), e, error) &&  // its route is robot's
         Under("survey.targets.", survey_targets.IsValid(&e), e, error);
}

}  // namespace millimap
