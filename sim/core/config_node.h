#pragma once
// Checked access to a YAML document. Every error names the file, the line and the key path and
// says what was expected, e.g.
//   configs/radar/awr1443.yaml:14: key 'profile.slope_mhz_per_us': expected a number, got 'fast'
// Only the config layer (tools/config) and the scene formats use this; libraries take structs.

#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <memory>
#include <string>
#include <vector>

namespace millimap {

class ConfigNode {
 public:
  // Parses a file; a missing file or a YAML syntax error is an InputError naming the file.
  static ConfigNode LoadFile(const std::string& path);
  // Parses text; `name` stands for the file in error messages.
  static ConfigNode FromString(const std::string& text, const std::string& name);

  bool Has(const std::string& key) const;
  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }
  bool IsNull() const { return !node_.IsDefined() || node_.IsNull(); }

  // Child by key. A missing key gives a null node; converting it is an error naming the key.
  ConfigNode operator[](const std::string& key) const;
  // Element of a sequence; an error unless this is a sequence of more than `i` elements.
  ConfigNode At(size_t i) const;
  // Number of elements of a sequence or map, 0 for a scalar or null.
  size_t size() const;
  // Keys of a map, in file order.
  std::vector<std::string> Keys() const;

  // The value as T (double, int, bool, std::string, std::vector<double>, ...); an error if it is
  // missing or does not convert.
  template <typename T>
  T As() const;
  // The value at `key`, or `fallback` when the key is absent.
  template <typename T>
  T Get(const std::string& key, const T& fallback) const {
    return Has(key) ? (*this)[key].As<T>() : fallback;
  }
  // The value at `key`; an error naming the key when it is absent.
  template <typename T>
  T Require(const std::string& key) const {
    RequireKey(key);
    return (*this)[key].As<T>();
  }

  void RequireKey(const std::string& key) const;
  void RequireMap() const;
  void RequireSequence() const;
  // An error for any key of this map that is not in `known` (catches typos).
  void RejectUnknownKeys(std::initializer_list<const char*> known) const;
  void RejectUnknownKeys(const std::vector<std::string>& known) const;

  // Throws InputError("<file>:<line>: key '<path>': <what>").
  [[noreturn]] void Fail(const std::string& what) const;
  // "<file>:<line>: key '<path>'", the prefix Fail uses.
  std::string Where() const;

  const std::string& file() const { return *file_; }
  const std::string& key_path() const { return path_; }
  int line() const { return line_; }  // 1-based; 0 when unknown

 private:
  ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path, int line);
  std::string ChildPath(const std::string& key) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
  int line_ = 0;
};

// What a value of type T is called in error messages ("a number", "an integer", ...).
template <typename T>
const char* ExpectedName();

}  // namespace millimap
