#include "stride_model/yaml_params.h"

#include "llama_description/yaml_reader.h"

namespace stride_model {

using llama_description::YamlReader;

template <class T>
void YamlFields::bind(const std::string& key, T* target) {
  fields_[key] = [key, target](YamlReader& r) { return r.optional(key, target); };
}

void YamlFields::number(const std::string& key, double* target) { bind(key, target); }
void YamlFields::integer(const std::string& key, int* target) { bind(key, target); }
void YamlFields::unsignedInteger(const std::string& key, std::uint64_t* target) { bind(key, target); }
void YamlFields::numberList(const std::string& key, std::vector<double>* target) { bind(key, target); }

void YamlFields::controlDomain(ControlDomain* domain) {
  number("f_min", &domain->f_min);
  number("f_max", &domain->f_max);
  number("dy_min", &domain->dy_min);
  number("dy_max", &domain->dy_max);
}

Status YamlFields::read(const std::string& yaml_file) const {
  YamlReader r;
  LLAMA_RETURN_IF_ERROR(YamlReader::open(yaml_file, &r));
  for (const auto& [key, read_key] : fields_) LLAMA_RETURN_IF_ERROR(read_key(r));
  return r.finish();
}

}  // namespace stride_model
