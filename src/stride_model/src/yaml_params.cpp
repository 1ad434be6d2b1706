#include "stride_model/yaml_params.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace stride_model {

namespace {

Status wrongType(const std::string& key, const std::string& text, const char* expected) {
  return Status::failure("key '" + key + "' must be " + expected + ", got '" + text + "'");
}

Status parseNumber(const std::string& key, const std::string& text, double* out) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
    return wrongType(key, text, "a finite number");
  *out = v;
  return Status::success();
}

}  // namespace

void YamlFields::scalar(const std::string& key,
                        std::function<Status(const std::string&, const std::string&)> parse) {
  fields_[key] = {false, [parse](const std::string& k, const std::vector<std::string>& texts) {
                    return parse(k, texts.front());
                  }};
}

void YamlFields::number(const std::string& key, double* target) {
  scalar(key, [target](const std::string& k, const std::string& text) { return parseNumber(k, text, target); });
}

void YamlFields::integer(const std::string& key, int* target) {
  scalar(key, [target](const std::string& k, const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE || v < -2147483647L || v > 2147483647L)
      return wrongType(k, text, "an integer");
    *target = static_cast<int>(v);
    return Status::success();
  });
}

void YamlFields::unsignedInteger(const std::string& key, std::uint64_t* target) {
  scalar(key, [target](const std::string& k, const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const unsigned long long v = std::strtoull(text.c_str(), &end, 10);
    if (text.empty() || text[0] == '-' || *end != '\0' || errno == ERANGE)
      return wrongType(k, text, "a non-negative integer");
    *target = static_cast<std::uint64_t>(v);
    return Status::success();
  });
}

void YamlFields::numberList(const std::string& key, std::vector<double>* target) {
  fields_[key] = {true, [target](const std::string& k, const std::vector<std::string>& texts) {
                    std::vector<double> values(texts.size());
                    for (std::size_t i = 0; i < texts.size(); ++i) {
                      const Status s = parseNumber(k + "[" + std::to_string(i) + "]", texts[i], &values[i]);
                      if (!s.ok()) return s;
                    }
                    *target = values;
                    return Status::success();
                  }};
}

void YamlFields::controlDomain(ControlDomain* domain) {
  number("f_min", &domain->f_min);
  number("f_max", &domain->f_max);
  number("dy_min", &domain->dy_min);
  number("dy_max", &domain->dy_max);
}

Status YamlFields::read(const std::string& yaml_file) const {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_file);
  } catch (const YAML::Exception& e) {
    return Status::failure(yaml_file + ": " + e.what());
  }
  if (root.IsNull()) return Status::success();  // an empty file keeps every default
  if (!root.IsMap()) return Status::failure(yaml_file + ": expected a map of parameters");
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    auto it = fields_.find(key);
    if (it == fields_.end()) return Status::failure(yaml_file + ": unknown key '" + key + "'");
    std::vector<std::string> texts;
    if (it->second.list) {
      if (!entry.second.IsSequence()) return Status::failure(yaml_file + ": key '" + key + "' must be a list");
      for (const auto& item : entry.second) {
        if (!item.IsScalar()) return Status::failure(yaml_file + ": key '" + key + "' must be a list of numbers");
        texts.push_back(item.Scalar());
      }
    } else {
      if (!entry.second.IsScalar()) return Status::failure(yaml_file + ": key '" + key + "' must be a scalar");
      texts.push_back(entry.second.Scalar());
    }
    const Status s = it->second.set(key, texts);
    if (!s.ok()) return Status::failure(yaml_file + ": " + s.error);
  }
  return Status::success();
}

}  // namespace stride_model
