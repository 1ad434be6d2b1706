// predict [--gait G] [--model FILE] F P [--json]: one stride prediction of the stride model of a gait.
#include <cstdio>

#include "stride_model/cli.h"
#include "stride_model/stride_model.h"

int main(int argc, char** argv) {
  using namespace stride_model;
  CLI::App app{"Predicts the mean yaw rate, velocities and power of one stride at (F, P) of a gait.", "predict"};
  std::string model_file, gait_name = "trot";
  double f = 0.0, dy = 0.0;
  bool as_json = false;
  app.add_option("--gait", gait_name, "trot, turn or sidestep: its installed model (default: trot)");
  app.add_option("--model", model_file, "model file (default: the installed model of the gait)");
  app.add_option("F", f, "stride frequency [Hz]")->required();
  app.add_option("P", dy, "the gait's parameter: trot DY [-], turn yaw [rad], sidestep lateral [m]")->required();
  app.add_flag("--json", as_json, "print a JSON object on stdout");
  const int code = cli::parse(app, argc, argv);
  if (code >= 0) return code;

  Gait gait;
  if (!llama_world::parseGait(gait_name, &gait))
    return cli::fail("predict", "--gait " + gait_name + " is not one of trot, turn, sidestep");
  if (model_file.empty()) model_file = defaultModelFile(gait);
  StrideModel model;
  Status s = StrideModel::load(model_file, &model);
  if (!s.ok()) return cli::fail("predict", s.error);
  if (model.domain().gait != gait) {
    return cli::fail("predict", model_file + " is a model of the " + llama_world::gaitName(model.domain().gait) +
                                    ", not of the " + gait_name);
  }
  const std::string parameter = llama_world::gaitParameterName(gait);
  Prediction p{};
  s = model.predictChecked(f, dy, &p);
  if (!s.ok()) return cli::fail("predict", s.error);
  if (as_json) {
    cli::printJson({{"f", f},
                    {"gait", gait_name},
                    {parameter, dy},
                    {"omega_radps", p.omega},
                    {"vx_mps", p.vx},
                    {"vy_mps", p.vy},
                    {"power_W", p.power},
                    {"model", model_file},
                    {"source", model.metadata().source}});
  } else {
    std::printf("%s f=%g Hz %s=%g -> omega=%.4f rad/s vx=%.4f m/s vy=%.4f m/s power=%.1f W\n", gait_name.c_str(), f,
                parameter.c_str(), dy, p.omega, p.vx, p.vy, p.power);
  }
  return 0;
}
