#include "stride_model/yaml_params.h"

#include <yaml-cpp/yaml.h>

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

namespace {

Status parseGaitName(const std::string& name, Gait* gait) {
  return llama_world::parseGait(name, gait) ? Status::success()
                                            : Status::failure("'" + name + "' is not one of trot, turn, sidestep");
}

}  // namespace

void YamlFields::gait(const std::string& key, Gait* target) {
  fields_[key] = [key, target](YamlReader& r) { return r.optional(key, target, &parseGaitName); };
}

void YamlFields::gaitList(const std::string& key, std::vector<Gait>* target) {
  fields_[key] = [key, target](YamlReader& r) {
    if (!r.has(key)) return Status::success();
    const YAML::Node list = r.node(key);
    if (!list.IsSequence() || list.size() == 0) return r.fail(key + ": expected a list of gait names");
    std::vector<Gait> gaits;
    for (const YAML::Node& item : list) {
      Gait g;
      const Status s = item.IsScalar() ? parseGaitName(item.Scalar(), &g) : Status::failure("expected a gait name");
      if (!s.ok()) return r.fail(key + ": " + s.error);
      for (Gait seen : gaits)
        if (seen == g) return r.fail(key + ": " + llama_world::gaitName(g) + " is listed twice");
      gaits.push_back(g);
    }
    *target = gaits;
    return Status::success();
  };
}

void YamlFields::gaitDomains(GaitDomains* domains) {
  number("f_min", &domains->f_min);
  number("f_max", &domains->f_max);
  for (int g = 0; g < llama_world::kNumGaits; ++g) {
    const std::string name = llama_world::gaitParameterName(static_cast<Gait>(g));
    number(name + "_min", &domains->parameter[g][0]);
    number(name + "_max", &domains->parameter[g][1]);
  }
}

Status YamlFields::read(const std::string& yaml_file) const {
  YamlReader r;
  LLAMA_RETURN_IF_ERROR(YamlReader::open(yaml_file, &r));
  for (const auto& [key, read_key] : fields_) LLAMA_RETURN_IF_ERROR(read_key(r));
  return r.finish();
}

}  // namespace stride_model
