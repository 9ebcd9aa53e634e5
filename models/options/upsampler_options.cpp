#include "models/options/upsampler_options.h"

#include "models/options/train_option_fields.h"

namespace millimap::models {
namespace {

bool Fail(std::string* error, const std::string& key, const std::string& what) {
  if (error != nullptr) *error = "key '" + key + "': " + what;
  return false;
}

}  // namespace

// The rules of each key are in the field tables (train_option_fields.cpp).
bool UpsamplerNetworkOptions::IsValid(std::string* error) const {
  return CheckFields(UpsamplerNetworkFields(), *this, error, "network.");
}

bool UpsamplerTrainOptions::IsValid(std::string* error) const {
  if (!network.IsValid(error) || !CheckFields(UpsamplerSettingsFields(), *this, error)) {
    return false;
  }
  if (!(bce + dice > 0)) return Fail(error, "loss", "expected bce + dice > 0");
  return true;
}

}  // namespace millimap::models
