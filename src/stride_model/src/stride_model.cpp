#include "stride_model/stride_model.h"

#include "llama_description/files.h"
#include "stride_model/json_io.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace stride_model {

using nlohmann::json;

namespace {

constexpr const char* kFormat = "stride_model/mlp";
constexpr int kFormatVersion = 1;
const std::array<int, 4> kLayerSizes = {StrideMlp::kInputs, StrideMlp::kHidden1, StrideMlp::kHidden2,
                                        StrideMlp::kOutputs};
const std::array<const char*, 3> kActivations = {"logistic", "logistic", "linear"};
// The second input is named by the gait (llama_world::gaitParameterName()).
constexpr const char* kFrequencyInput = "f";

// Shortest text that reads back as the same double.
std::string num(double x) { return json(x).dump(); }

// ---- writing ---------------------------------------------------------------------------------

template <typename M>
json matrixRows(const M& m) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

template <typename V>
json vectorArray(const V& v) {
  json a = json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

// ---- reading: each reader names the JSON path of what is wrong --------------------------------

Status fieldOf(const json& obj, const std::string& path, const char* key, const json** out) {
  if (!obj.is_object()) return Status::failure(path + " must be an object");
  auto it = obj.find(key);
  if (it == obj.end()) return Status::failure("missing field '" + (path.empty() ? "" : path + ".") + key + "'");
  *out = &*it;
  return Status::success();
}

Status readNumber(const json& v, const std::string& path, double* out) {
  if (!v.is_number()) return Status::failure(path + " must be a number, got " + std::string(v.type_name()));
  const double x = v.get<double>();
  if (!std::isfinite(x)) return Status::failure(path + " is not a finite number");
  *out = x;
  return Status::success();
}

Status readString(const json& v, const std::string& path, std::string* out) {
  if (!v.is_string()) return Status::failure(path + " must be a string");
  *out = v.get<std::string>();
  return Status::success();
}

Status readCount(const json& v, const std::string& path, std::uint64_t* out) {
  if (!v.is_number_unsigned()) {
    if (v.is_number_integer() && v.get<std::int64_t>() >= 0) {
      *out = static_cast<std::uint64_t>(v.get<std::int64_t>());
      return Status::success();
    }
    return Status::failure(path + " must be a non-negative integer");
  }
  *out = v.get<std::uint64_t>();
  return Status::success();
}

Status readNumberField(const json& obj, const std::string& path, const char* key, double* out) {
  const json* v;
  LLAMA_RETURN_IF_ERROR(fieldOf(obj, path, key, &v));
  return readNumber(*v, path + "." + key, out);
}

Status readCountField(const json& obj, const std::string& path, const char* key, std::uint64_t* out) {
  const json* v;
  LLAMA_RETURN_IF_ERROR(fieldOf(obj, path, key, &v));
  return readCount(*v, path + "." + key, out);
}

Status readStringField(const json& obj, const std::string& path, const char* key, std::string* out) {
  const json* v;
  LLAMA_RETURN_IF_ERROR(fieldOf(obj, path, key, &v));
  return readString(*v, path + "." + key, out);
}

template <typename V>
Status readVector(const json& v, const std::string& path, V* out) {
  if (!v.is_array()) return Status::failure(path + " must be an array");
  if (static_cast<Eigen::Index>(v.size()) != out->size())
    return Status::failure(path + " has " + std::to_string(v.size()) + " entries, expected " +
                           std::to_string(out->size()));
  for (Eigen::Index i = 0; i < out->size(); ++i)
    LLAMA_RETURN_IF_ERROR(readNumber(v[static_cast<std::size_t>(i)], path + "[" + std::to_string(i) + "]", &(*out)(i)));
  return Status::success();
}

template <typename M>
Status readMatrix(const json& v, const std::string& path, M* out) {
  if (!v.is_array()) return Status::failure(path + " must be an array of rows");
  if (static_cast<Eigen::Index>(v.size()) != out->rows())
    return Status::failure(path + " has " + std::to_string(v.size()) + " rows, expected " +
                           std::to_string(out->rows()));
  for (Eigen::Index r = 0; r < out->rows(); ++r) {
    const json& row = v[static_cast<std::size_t>(r)];
    const std::string rp = path + "[" + std::to_string(r) + "]";
    if (!row.is_array()) return Status::failure(rp + " must be an array");
    if (static_cast<Eigen::Index>(row.size()) != out->cols())
      return Status::failure(rp + " has " + std::to_string(row.size()) + " columns, expected " +
                             std::to_string(out->cols()));
    for (Eigen::Index c = 0; c < out->cols(); ++c)
      LLAMA_RETURN_IF_ERROR(
          readNumber(row[static_cast<std::size_t>(c)], rp + "[" + std::to_string(c) + "]", &(*out)(r, c)));
  }
  return Status::success();
}

template <typename W, typename B>
Status readLayer(const json& layers, std::size_t i, W* w, B* b) {
  const std::string path = "weights[" + std::to_string(i) + "]";
  const json* wv;
  const json* bv;
  LLAMA_RETURN_IF_ERROR(fieldOf(layers[i], path, "W", &wv));
  LLAMA_RETURN_IF_ERROR(readMatrix(*wv, path + ".W", w));
  LLAMA_RETURN_IF_ERROR(fieldOf(layers[i], path, "b", &bv));
  return readVector(*bv, path + ".b", b);
}

template <int kDim>
Status readNormalization(const json& root, const char* key, Normalization<kDim>* n) {
  const json* obj;
  const json* v;
  LLAMA_RETURN_IF_ERROR(fieldOf(root, "", key, &obj));
  LLAMA_RETURN_IF_ERROR(fieldOf(*obj, key, "offset", &v));
  LLAMA_RETURN_IF_ERROR(readVector(*v, std::string(key) + ".offset", &n->offset));
  LLAMA_RETURN_IF_ERROR(fieldOf(*obj, key, "scale", &v));
  LLAMA_RETURN_IF_ERROR(readVector(*v, std::string(key) + ".scale", &n->scale));
  for (int i = 0; i < kDim; ++i)
    if (!(n->scale(i) > 0.0))
      return Status::failure(std::string(key) + ".scale[" + std::to_string(i) + "] must be positive, got " +
                             num(n->scale(i)));
  return Status::success();
}

Status readR2(const json& obj, const std::string& path, R2Scores* s) {
  for (int k = 0; k < kNumOutputs; ++k)
    LLAMA_RETURN_IF_ERROR(readNumberField(obj, path, outputName(k), &s->per_output[k]));
  return readNumberField(obj, path, "overall", &s->overall);
}

Status readMetadata(const json& root, ModelMetadata* m) {
  const json* md;
  LLAMA_RETURN_IF_ERROR(fieldOf(root, "", "metadata", &md));
  const std::string p = "metadata";
  std::uint64_t count = 0;
  LLAMA_RETURN_IF_ERROR(readStringField(*md, p, "source", &m->source));
  LLAMA_RETURN_IF_ERROR(readCountField(*md, p, "samples", &count));
  m->samples = count;
  LLAMA_RETURN_IF_ERROR(readNumberField(*md, p, "r2_validation", &m->r2_validation));
  const json* r2;
  LLAMA_RETURN_IF_ERROR(fieldOf(*md, p, "r2", &r2));
  const json* split;
  LLAMA_RETURN_IF_ERROR(fieldOf(*r2, p + ".r2", "train", &split));
  LLAMA_RETURN_IF_ERROR(readR2(*split, p + ".r2.train", &m->r2_train));
  LLAMA_RETURN_IF_ERROR(fieldOf(*r2, p + ".r2", "validation", &split));
  LLAMA_RETURN_IF_ERROR(readR2(*split, p + ".r2.validation", &m->r2_val));
  LLAMA_RETURN_IF_ERROR(fieldOf(*r2, p + ".r2", "test", &split));
  LLAMA_RETURN_IF_ERROR(readR2(*split, p + ".r2.test", &m->r2_test));
  const json* splits;
  LLAMA_RETURN_IF_ERROR(fieldOf(*md, p, "split_samples", &splits));
  LLAMA_RETURN_IF_ERROR(readCountField(*splits, p + ".split_samples", "train", &count));
  m->train_samples = count;
  LLAMA_RETURN_IF_ERROR(readCountField(*splits, p + ".split_samples", "validation", &count));
  m->validation_samples = count;
  LLAMA_RETURN_IF_ERROR(readCountField(*splits, p + ".split_samples", "test", &count));
  m->test_samples = count;
  LLAMA_RETURN_IF_ERROR(readStringField(*md, p, "dataset_hash", &m->dataset_hash));
  LLAMA_RETURN_IF_ERROR(readCountField(*md, p, "seed", &m->seed));
  LLAMA_RETURN_IF_ERROR(readStringField(*md, p, "training_date", &m->training_date));
  LLAMA_RETURN_IF_ERROR(readCountField(*md, p, "epochs", &count));
  m->epochs = static_cast<int>(count);
  LLAMA_RETURN_IF_ERROR(readCountField(*md, p, "best_epoch", &count));
  m->best_epoch = static_cast<int>(count);
  LLAMA_RETURN_IF_ERROR(readStringField(*md, p, "stop_reason", &m->stop_reason));
  const json* files;
  LLAMA_RETURN_IF_ERROR(fieldOf(*md, p, "data_files", &files));
  if (!files->is_array()) return Status::failure(p + ".data_files must be an array of strings");
  m->data_files.clear();
  for (std::size_t i = 0; i < files->size(); ++i) {
    std::string f;
    LLAMA_RETURN_IF_ERROR(readString((*files)[i], p + ".data_files[" + std::to_string(i) + "]", &f));
    m->data_files.push_back(f);
  }
  return Status::success();
}

Status checkStringList(const json& root, const char* key, const std::string* expected, std::size_t n) {
  const json* v;
  LLAMA_RETURN_IF_ERROR(fieldOf(root, "", key, &v));
  json want = json::array();
  for (std::size_t i = 0; i < n; ++i) want.push_back(expected[i]);
  if (*v != want) return Status::failure(std::string(key) + " must be " + want.dump() + ", got " + v->dump());
  return Status::success();
}

Status parseRoot(const json& root, StrideModel* model) {
  if (!root.is_object()) return Status::failure("top level must be a JSON object");
  std::string format;
  LLAMA_RETURN_IF_ERROR(readStringField(root, "", "format", &format));
  if (format != kFormat)
    return Status::failure("format must be \"" + std::string(kFormat) + "\", got \"" + format + "\"");
  std::uint64_t version = 0;
  LLAMA_RETURN_IF_ERROR(readCountField(root, "", "format_version", &version));
  if (version != static_cast<std::uint64_t>(kFormatVersion))
    return Status::failure("format_version " + std::to_string(version) + " is not supported (expected " +
                           std::to_string(kFormatVersion) + ")");

  const json* layers;
  LLAMA_RETURN_IF_ERROR(fieldOf(root, "", "layers", &layers));
  json want_layers = json::array();
  for (int s : kLayerSizes) want_layers.push_back(s);
  if (*layers != want_layers)
    return Status::failure("layers must be " + want_layers.dump() + " (inputs, hidden, hidden, outputs), got " +
                           layers->dump());
  const std::string activations[] = {kActivations[0], kActivations[1], kActivations[2]};
  LLAMA_RETURN_IF_ERROR(checkStringList(root, "activations", activations, 3));
  ControlDomain domain;
  const json* d;
  LLAMA_RETURN_IF_ERROR(fieldOf(root, "", "domain", &d));
  if (d->contains("gait")) {  // absent: the trot (the files of before the gaits)
    std::string gait;
    LLAMA_RETURN_IF_ERROR(readStringField(*d, "domain", "gait", &gait));
    if (!llama_world::parseGait(gait, &domain.gait))
      return Status::failure("field 'domain.gait' is '" + gait + "', not one of trot, turn, sidestep");
  }
  const std::string parameter = llama_world::gaitParameterName(domain.gait);
  const std::string inputs[] = {kFrequencyInput, parameter};
  LLAMA_RETURN_IF_ERROR(checkStringList(root, "inputs", inputs, 2));
  const std::string outputs[] = {outputName(0), outputName(1), outputName(2), outputName(3)};
  LLAMA_RETURN_IF_ERROR(checkStringList(root, "outputs", outputs, kNumOutputs));
  LLAMA_RETURN_IF_ERROR(readNumberField(*d, "domain", "f_min", &domain.f_min));
  LLAMA_RETURN_IF_ERROR(readNumberField(*d, "domain", "f_max", &domain.f_max));
  LLAMA_RETURN_IF_ERROR(readNumberField(*d, "domain", (parameter + "_min").c_str(), &domain.dy_min));
  LLAMA_RETURN_IF_ERROR(readNumberField(*d, "domain", (parameter + "_max").c_str(), &domain.dy_max));
  LLAMA_RETURN_IF_ERROR(domain.validate());

  Normalization<2> in_norm;
  Normalization<kNumOutputs> out_norm;
  LLAMA_RETURN_IF_ERROR(readNormalization(root, "input_normalization", &in_norm));
  LLAMA_RETURN_IF_ERROR(readNormalization(root, "output_normalization", &out_norm));

  const json* weights;
  LLAMA_RETURN_IF_ERROR(fieldOf(root, "", "weights", &weights));
  if (!weights->is_array() || weights->size() != 3)
    return Status::failure("weights must be an array of 3 layers {W, b}");
  StrideMlp net;
  LLAMA_RETURN_IF_ERROR(readLayer(*weights, 0, &net.w1(), &net.b1()));
  LLAMA_RETURN_IF_ERROR(readLayer(*weights, 1, &net.w2(), &net.b2()));
  LLAMA_RETURN_IF_ERROR(readLayer(*weights, 2, &net.w3(), &net.b3()));

  ModelMetadata metadata;
  LLAMA_RETURN_IF_ERROR(readMetadata(root, &metadata));
  *model = StrideModel(net, in_norm, out_norm, domain, std::move(metadata));
  return Status::success();
}

bool allFinite(const StrideModel& m) {
  const ModelMetadata& md = m.metadata();
  bool ok = m.network().parameters().allFinite() && m.inputNormalization().offset.allFinite() &&
            m.inputNormalization().scale.allFinite() && m.outputNormalization().offset.allFinite() &&
            m.outputNormalization().scale.allFinite() && std::isfinite(md.r2_validation);
  for (const R2Scores* s : {&md.r2_train, &md.r2_val, &md.r2_test}) {
    ok = ok && std::isfinite(s->overall);
    for (double x : s->per_output) ok = ok && std::isfinite(x);
  }
  return ok;
}

}  // namespace

json r2ToJson(const R2Scores& s) {
  json o;
  for (int k = 0; k < kNumOutputs; ++k) o[outputName(k)] = s.per_output[k];
  o["overall"] = s.overall;
  return o;
}

std::array<bool, kNumOutputs> fittedOutputs(Gait gait) {
  switch (gait) {
    case Gait::kTurn:
      return {{true, false, false, true}};
    case Gait::kSidestep:
      return {{true, false, true, true}};
    case Gait::kTrot:
      break;
  }
  return {{true, true, true, true}};
}

const char* outputName(int index) {
  static const char* const kNames[kNumOutputs] = {"omega", "vx", "vy", "power"};
  return (index >= 0 && index < kNumOutputs) ? kNames[index] : "?";
}

Status ControlDomain::validate() const {
  if (!llama_world::isGait(gait)) return Status::failure("control domain names no gait");
  const std::string p = llama_world::gaitParameterName(gait);
  for (double x : {f_min, f_max, dy_min, dy_max})
    if (!std::isfinite(x)) return Status::failure("control domain bounds must be finite numbers");
  if (!(f_min < f_max)) return Status::failure("control domain needs f_min < f_max, got " + describe());
  if (!(dy_min < dy_max))
    return Status::failure("control domain needs " + p + "_min < " + p + "_max, got " + describe());
  return Status::success();
}

std::string ControlDomain::describe() const {
  const std::string range = "f in [" + num(f_min) + ", " + num(f_max) + "] Hz, " +
                            llama_world::gaitParameterName(gait) + " in [" + num(dy_min) + ", " + num(dy_max) + "]";
  return gait == Gait::kTrot ? range : std::string(llama_world::gaitName(gait)) + ": " + range;
}

ControlDomain GaitDomains::of(Gait gait) const {
  const auto& p = parameter[static_cast<int>(gait)];
  ControlDomain d;
  d.f_min = f_min;
  d.f_max = f_max;
  d.dy_min = p[0];
  d.dy_max = p[1];
  d.gait = gait;
  return d;
}

namespace detail {

PackedStrideMlp packStrideMlp(const StrideMlp& network, const Normalization<2>& input_norm,
                              const Normalization<kNumOutputs>& output_norm) {
  PackedStrideMlp p{};
  for (int j = 0; j < kKernelIn; ++j)
    for (int i = 0; i < kKernelH1; ++i) p.w1[j][i] = network.w1()(i, j);
  for (int j = 0; j < kKernelH1; ++j)
    for (int i = 0; i < kKernelH2; ++i) p.w2[j][i] = network.w2()(i, j);
  for (int j = 0; j < kKernelH2; ++j)
    for (int k = 0; k < kKernelOut; ++k) p.w3[j][k] = network.w3()(k, j);
  for (int i = 0; i < kKernelH1; ++i) p.b1[i] = network.b1()(i);
  for (int i = 0; i < kKernelH2; ++i) p.b2[i] = network.b2()(i);
  for (int k = 0; k < kKernelOut; ++k) {
    p.b3[k] = network.b3()(k);
    p.out_offset[k] = output_norm.offset(k);
    p.out_scale[k] = output_norm.scale(k);
  }
  for (int j = 0; j < kKernelIn; ++j) {
    p.in_offset[j] = input_norm.offset(j);
    p.in_inv_scale[j] = 1.0 / input_norm.scale(j);
  }
  return p;
}

}  // namespace detail

StrideModel::StrideModel()
    : StrideModel(StrideMlp(), Normalization<2>(), Normalization<kNumOutputs>(), ControlDomain(), ModelMetadata()) {}

StrideModel::StrideModel(const StrideMlp& network, const Normalization<2>& input_norm,
                         const Normalization<kNumOutputs>& output_norm, const ControlDomain& domain,
                         ModelMetadata metadata)
    : network_(network),
      input_norm_(input_norm),
      output_norm_(output_norm),
      domain_(domain),
      metadata_(std::move(metadata)),
      packed_(detail::packStrideMlp(network, input_norm, output_norm)),
      kernel_(detail::selectPredictKernel()) {}

Prediction StrideModel::predict(double f, double dy) const {
  const double control[2] = {f, dy};
  double y[4];
  kernel_(packed_, control, 1, y);
  return {y[0], y[1], y[2], y[3]};
}

Status StrideModel::predictChecked(double f, double dy, Prediction* out) const {
  if (!domain_.contains(f, dy))
    return Status::failure("control (f=" + num(f) + " Hz, " + llama_world::gaitParameterName(domain_.gait) + "=" +
                           num(dy) + ") is outside the model's domain " + domain_.describe() +
                           "; the model does not extrapolate");
  *out = predict(f, dy);
  return Status::success();
}

void StrideModel::predictBatch(const Eigen::Ref<const Eigen::Matrix2Xd>& controls, Eigen::Matrix4Xd* out) const {
  const Eigen::Index n = controls.cols();
  if (out->cols() != n) out->resize(kNumOutputs, n);
  if (controls.outerStride() == 2) {
    kernel_(packed_, controls.data(), static_cast<long>(n), out->data());
  } else {
    for (Eigen::Index c = 0; c < n; ++c) kernel_(packed_, controls.col(c).data(), 1, out->col(c).data());
  }
}

StrideModel::Jacobian StrideModel::jacobian(double f, double dy) const {
  const Eigen::Vector2d xn = input_norm_.normalize(Eigen::Vector2d(f, dy));
  return output_norm_.scale.asDiagonal() * network_.inputJacobian(xn) * input_norm_.scale.cwiseInverse().asDiagonal();
}

std::string StrideModel::toJson() const {
  json root;
  root["format"] = kFormat;
  root["format_version"] = kFormatVersion;
  root["layers"] = kLayerSizes;
  root["activations"] = json::array({kActivations[0], kActivations[1], kActivations[2]});
  const std::string parameter = llama_world::gaitParameterName(domain_.gait);
  root["inputs"] = json::array({kFrequencyInput, parameter});
  root["outputs"] = json::array({outputName(0), outputName(1), outputName(2), outputName(3)});
  root["domain"] = {{"f_min", domain_.f_min},
                    {"f_max", domain_.f_max},
                    {parameter + "_min", domain_.dy_min},
                    {parameter + "_max", domain_.dy_max}};
  if (domain_.gait != Gait::kTrot) root["domain"]["gait"] = llama_world::gaitName(domain_.gait);
  root["input_normalization"] = {{"offset", vectorArray(input_norm_.offset)},
                                 {"scale", vectorArray(input_norm_.scale)}};
  root["output_normalization"] = {{"offset", vectorArray(output_norm_.offset)},
                                  {"scale", vectorArray(output_norm_.scale)}};
  root["weights"] = json::array({{{"W", matrixRows(network_.w1())}, {"b", vectorArray(network_.b1())}},
                                 {{"W", matrixRows(network_.w2())}, {"b", vectorArray(network_.b2())}},
                                 {{"W", matrixRows(network_.w3())}, {"b", vectorArray(network_.b3())}}});
  const ModelMetadata& m = metadata_;
  json md;
  md["source"] = m.source;
  md["samples"] = m.samples;
  md["split_samples"] = {{"train", m.train_samples}, {"validation", m.validation_samples}, {"test", m.test_samples}};
  md["r2_validation"] = m.r2_validation;
  md["r2"] = {{"train", r2ToJson(m.r2_train)}, {"validation", r2ToJson(m.r2_val)}, {"test", r2ToJson(m.r2_test)}};
  md["dataset_hash"] = m.dataset_hash;
  md["seed"] = m.seed;
  md["training_date"] = m.training_date;
  md["epochs"] = m.epochs;
  md["best_epoch"] = m.best_epoch;
  md["stop_reason"] = m.stop_reason;
  md["data_files"] = m.data_files;
  root["metadata"] = md;
  // nlohmann writes doubles in the shortest form that parses back to the same bits.
  return root.dump(1) + "\n";
}

Status StrideModel::save(const std::string& file) const {
  if (!allFinite(*this)) return Status::failure("refusing to save " + file + ": the model has non-finite numbers");
  return llama_description::writeFileAtomically(file, toJson());
}

Status StrideModel::parse(const std::string& json_text, const std::string& origin, StrideModel* model) {
  json root;
  try {
    root = json::parse(json_text);
  } catch (const json::exception& e) {  // parse errors, and number overflow such as 1e999
    return Status::failure(origin + ": not valid JSON: " + e.what());
  }
  StrideModel parsed;
  const Status s = parseRoot(root, &parsed);
  if (!s.ok()) return Status::failure(origin + ": " + s.error);
  *model = std::move(parsed);
  return Status::success();
}

Status StrideModel::load(const std::string& file, StrideModel* model) {
  LLAMA_RETURN_IF_ERROR(llama_description::refuseNonRegularFile(file));
  std::ifstream is(file, std::ios::binary);
  if (!is) return Status::failure("cannot open model file " + file);
  std::stringstream buffer;
  buffer << is.rdbuf();
  return parse(buffer.str(), file, model);
}

std::string defaultModelFile() { return std::string(STRIDE_MODEL_SHARE_DIR) + "/models/default.json"; }

std::string defaultModelFile(Gait gait) {
  if (gait == Gait::kTrot) return defaultModelFile();
  return std::string(STRIDE_MODEL_SHARE_DIR) + "/models/" + llama_world::gaitName(gait) + ".json";
}

}  // namespace stride_model
