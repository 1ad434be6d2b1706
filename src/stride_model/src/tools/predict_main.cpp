// predict [--model FILE] F DY [--json]: one stride prediction of the stride model.
#include <cstdio>

#include "stride_model/cli.h"
#include "stride_model/stride_model.h"

int main(int argc, char** argv) {
  using namespace stride_model;
  CLI::App app{"Predicts the mean yaw rate, velocities and power of one stride at (F, DY).", "predict"};
  std::string model_file = defaultModelFile();
  double f = 0.0, dy = 0.0;
  bool as_json = false;
  app.add_option("--model", model_file, "model file (default: the installed default model)");
  app.add_option("F", f, "stride frequency [Hz]")->required();
  app.add_option("DY", dy, "turn gain DY [-]")->required();
  app.add_flag("--json", as_json, "print a JSON object on stdout");
  const int code = cli::parse(app, argc, argv);
  if (code >= 0) return code;

  StrideModel model;
  Status s = StrideModel::load(model_file, &model);
  if (!s.ok()) return cli::fail("predict", s.error);
  Prediction p{};
  s = model.predictChecked(f, dy, &p);
  if (!s.ok()) return cli::fail("predict", s.error);
  if (as_json) {
    cli::printJson({{"f", f},
                    {"dy", dy},
                    {"omega_radps", p.omega},
                    {"vx_mps", p.vx},
                    {"vy_mps", p.vy},
                    {"power_W", p.power},
                    {"model", model_file},
                    {"source", model.metadata().source}});
  } else {
    std::printf("f=%g Hz dy=%g m -> omega=%.4f rad/s vx=%.4f m/s vy=%.4f m/s power=%.1f W\n", f, dy, p.omega, p.vx,
                p.vy, p.power);
  }
  return 0;
}
