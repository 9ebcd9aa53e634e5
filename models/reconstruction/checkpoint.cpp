#include "models/reconstruction/checkpoint.h"

#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "models/reconstruction/training_common.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"

namespace millimap::models {
namespace {

using Shapes = std::map<std::string, std::vector<int64_t>>;

Shapes ShapesOf(const torch::nn::Module& module) {
  Shapes shapes;
  for (const auto& p : module.named_parameters()) shapes[p.key()] = p.value().sizes().vec();
  for (const auto& b : module.named_buffers()) shapes[b.key()] = b.value().sizes().vec();
  return shapes;
}

std::string ShapeText(const std::vector<int64_t>& shape) {
  std::ostringstream s;
  s << "[";
  for (size_t i = 0; i < shape.size(); ++i) s << (i ? ", " : "") << shape[i];
  return s.str() + "]";
}

// Through memory: an archive saved to a file takes the file's name (a temporary's, with the
// process id) as its folder inside the zip, so two identical models would differ in bytes.
void Save(torch::serialize::OutputArchive& archive, const std::string& path) {
  std::ostringstream bytes;
  archive.save_to(bytes);
  WriteFileAtomic(path, bytes.str());
}

torch::serialize::InputArchive Open(const std::string& path, const std::string& what) {
  RequireInput(std::filesystem::is_regular_file(path), path, "missing (" + what + " weights)");
  torch::serialize::InputArchive archive;
  try {
    archive.load_from(path);
  } catch (const std::exception&) {
    ThrowInputError(path, "not a readable model archive (truncated, or not a saved model)");
  }
  return archive;
}

void ReadModule(torch::serialize::InputArchive& archive, torch::nn::Module& module,
                const std::string& path, const std::string& what) {
  const Shapes expected = ShapesOf(module);
  try {
    module.load(archive);
  } catch (const std::exception& e) {
    ThrowInputError(path, "not " + what + " weights of this architecture: " +
                              FirstLine(e.what()));
  }
  const Shapes loaded = ShapesOf(module);
  for (const auto& [name, shape] : expected) {
    const std::vector<int64_t>& got = loaded.at(name);
    RequireInput(got == shape, path,
                 "not " + what + " weights of this architecture: " + name + " is " +
                     ShapeText(got) + ", the sidecar's architecture has " + ShapeText(shape));
  }
}

}  // namespace

void SaveModule(torch::nn::Module& module, const std::string& path) {
  torch::serialize::OutputArchive archive;
  module.save(archive);
  Save(archive, path);
}

void LoadModule(torch::nn::Module& module, const std::string& path, const std::string& what) {
  torch::serialize::InputArchive archive = Open(path, what);
  ReadModule(archive, module, path, what);
}

void SaveTrainingState(const TrainingState& state, const std::string& path) {
  torch::serialize::OutputArchive archive;
  const auto add = [&archive](const char* key, auto* saveable) {
    if (saveable == nullptr) return;
    torch::serialize::OutputArchive part;
    saveable->save(part);
    archive.write(key, part);
  };
  add("generator", state.generator);
  add("discriminator", state.discriminator);
  add("generator_optimizer", state.generator_optimizer);
  add("discriminator_optimizer", state.discriminator_optimizer);
  archive.write("step", torch::tensor(state.step, torch::kInt64));
  Save(archive, path);
}

int64_t LoadTrainingState(const TrainingState& state, const std::string& path) {
  torch::serialize::InputArchive archive = Open(path, "training state");
  const auto part = [&](const char* key) {
    torch::serialize::InputArchive sub;
    try {
      archive.read(key, sub);
    } catch (const std::exception& e) {
      ThrowInputError(path, std::string("no '") + key + "' in this training state: " +
                                FirstLine(e.what()));
    }
    return sub;
  };
  {
    torch::serialize::InputArchive g = part("generator");
    ReadModule(g, *state.generator, path, "generator");
  }
  if (state.discriminator != nullptr) {
    torch::serialize::InputArchive d = part("discriminator");
    ReadModule(d, *state.discriminator, path, "discriminator");
  }
  try {
    torch::serialize::InputArchive g = part("generator_optimizer");
    state.generator_optimizer->load(g);
    if (state.discriminator_optimizer != nullptr) {
      torch::serialize::InputArchive d = part("discriminator_optimizer");
      state.discriminator_optimizer->load(d);
    }
    torch::Tensor step;
    archive.read("step", step);
    return step.item<int64_t>();
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    ThrowInputError(path, "not a training state of this configuration: " + FirstLine(e.what()));
  }
}

}  // namespace millimap::models
