#include "sim/core/config_node.h"

#include <cstdint>
#include <fstream>
#include <sstream>

#include "sim/core/error.h"

namespace millimap {
namespace {

int LineOf(const YAML::Node& node, int fallback) {
  if (!node.IsDefined()) return fallback;
  const int line = node.Mark().line;
  return line >= 0 ? line + 1 : fallback;
}

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  return "a map";
}

}  // namespace

template <> const char* ExpectedName<double>() { return "a number"; }
template <> const char* ExpectedName<float>() { return "a number"; }
template <> const char* ExpectedName<int>() { return "an integer"; }
template <> const char* ExpectedName<int64_t>() { return "an integer"; }
template <> const char* ExpectedName<uint64_t>() { return "a non-negative integer"; }
template <> const char* ExpectedName<unsigned>() { return "a non-negative integer"; }
template <> const char* ExpectedName<bool>() { return "true or false"; }
template <> const char* ExpectedName<std::string>() { return "a string"; }
template <> const char* ExpectedName<std::vector<double>>() { return "a list of numbers"; }
template <> const char* ExpectedName<std::vector<int>>() { return "a list of integers"; }
template <> const char* ExpectedName<std::vector<std::string>>() { return "a list of strings"; }

ConfigNode::ConfigNode(YAML::Node node, std::shared_ptr<const std::string> file, std::string path,
                       int line)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), line_(line) {}

ConfigNode ConfigNode::LoadFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) ThrowInputError(path, "cannot open file");
  std::stringstream text;
  text << in.rdbuf();
  return FromString(text.str(), path);
}

ConfigNode ConfigNode::FromString(const std::string& text, const std::string& name) {
  auto file = std::make_shared<const std::string>(name);
  try {
    YAML::Node root = YAML::Load(text);
    return ConfigNode(root, file, "", 1);
  } catch (const YAML::Exception& e) {
    ThrowInputError(name + ":" + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
}

std::string ConfigNode::ChildPath(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool ConfigNode::Has(const std::string& key) const {
  if (!node_.IsMap()) return false;
  const YAML::Node child = node_[key];
  return child.IsDefined() && !child.IsNull();
}

ConfigNode ConfigNode::operator[](const std::string& key) const {
  if (!node_.IsMap()) return ConfigNode(YAML::Node(), file_, ChildPath(key), line_);
  const YAML::Node child = node_[key];
  return ConfigNode(child, file_, ChildPath(key), LineOf(child, line_));
}

ConfigNode ConfigNode::At(size_t i) const {
  RequireSequence();
  const std::string child_path = path_ + "[" + std::to_string(i) + "]";
  if (i >= node_.size()) Fail("has no element " + std::to_string(i));
  const YAML::Node child = node_[i];
  return ConfigNode(child, file_, child_path, LineOf(child, line_));
}

size_t ConfigNode::size() const {
  return (node_.IsSequence() || node_.IsMap()) ? node_.size() : 0;
}

std::vector<std::string> ConfigNode::Keys() const {
  std::vector<std::string> keys;
  if (!node_.IsMap()) return keys;
  for (const auto& kv : node_) keys.push_back(kv.first.as<std::string>());
  return keys;
}

template <typename T>
T ConfigNode::As() const {
  if (IsNull()) Fail(std::string("is missing; expected ") + ExpectedName<T>());
  try {
    return node_.as<T>();
  } catch (const YAML::Exception&) {
    Fail(std::string("expected ") + ExpectedName<T>() + ", got " + Describe(node_));
  }
}

template double ConfigNode::As<double>() const;
template float ConfigNode::As<float>() const;
template int ConfigNode::As<int>() const;
template int64_t ConfigNode::As<int64_t>() const;
template uint64_t ConfigNode::As<uint64_t>() const;
template unsigned ConfigNode::As<unsigned>() const;
template bool ConfigNode::As<bool>() const;
template std::string ConfigNode::As<std::string>() const;
template std::vector<double> ConfigNode::As<std::vector<double>>() const;
template std::vector<int> ConfigNode::As<std::vector<int>>() const;
template std::vector<std::string> ConfigNode::As<std::vector<std::string>>() const;

void ConfigNode::RequireKey(const std::string& key) const {
  if (!Has(key)) (*this)[key].Fail("is missing");
}

void ConfigNode::RequireMap() const {
  if (!node_.IsMap()) Fail("expected a map of keys, got " + Describe(node_));
}

void ConfigNode::RequireSequence() const {
  if (!node_.IsSequence()) Fail("expected a list, got " + Describe(node_));
}

void ConfigNode::RejectUnknownKeys(std::initializer_list<const char*> known) const {
  RejectUnknownKeys(std::vector<std::string>(known.begin(), known.end()));
}

void ConfigNode::RejectUnknownKeys(const std::vector<std::string>& known) const {
  for (const std::string& key : Keys()) {
    bool found = false;
    for (const std::string& k : known) found = found || key == k;
    if (!found) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      (*this)[key].Fail("unknown key; expected one of: " + list);
    }
  }
}

std::string ConfigNode::Where() const {
  std::string where = *file_;
  if (line_ > 0) where += ":" + std::to_string(line_);
  if (!path_.empty()) where += ": key '" + path_ + "'";
  return where;
}

void ConfigNode::Fail(const std::string& what) const { ThrowInputError(Where(), what); }

}  // namespace millimap
