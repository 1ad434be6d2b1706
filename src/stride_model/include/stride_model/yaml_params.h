#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "llama_description/params.h"
#include "llama_description/yaml_reader.h"
#include "stride_model/stride_model.h"

namespace stride_model {

using llama_description::Status;

/// Binds keys of a flat YAML map to variables, all optional (llama_description::YamlReader's
/// rules): read() fails, naming the key, on unknown keys, values of the wrong type and non-finite
/// numbers; keys absent from the file keep their value.
class YamlFields {
 public:
  void number(const std::string& key, double* target);
  void integer(const std::string& key, int* target);
  void unsignedInteger(const std::string& key, std::uint64_t* target);
  /// A YAML sequence of finite numbers (flow [a, b] or block style).
  void numberList(const std::string& key, std::vector<double>* target);
  Status read(const std::string& yaml_file) const;
  /// A gait by name ("trot", "turn", "sidestep").
  void gait(const std::string& key, Gait* target);
  /// A non-empty YAML sequence of distinct gait names.
  void gaitList(const std::string& key, std::vector<Gait>* target);
  /// Binds f_min, f_max and the parameter bounds of every gait: dy_min, dy_max, yaw_min, yaw_max,
  /// lateral_min, lateral_max.
  void gaitDomains(GaitDomains* domains);

  /// read() into the variables bound to @p candidate, then candidate.validate(); on success
  /// copies @p candidate to @p out. Errors name the file.
  template <class Params>
  Status readValidated(const std::string& yaml_file, const Params& candidate, Params* out) const {
    Status s = read(yaml_file);
    if (!s.ok()) return s;
    s = candidate.validate();
    if (!s.ok()) return Status::failure(yaml_file + ": " + s.error);
    *out = candidate;
    return Status::success();
  }

 private:
  template <class T>
  void bind(const std::string& key, T* target);
  /// Per key: reads it from the file's map into its target.
  std::map<std::string, std::function<Status(llama_description::YamlReader&)>> fields_;
};

}  // namespace stride_model
