#include "encoder_choice.h"

#include "lithe/host/yaml_params.h"

namespace lithe::runner {

void add_encoder_options(CLI::App* cmd, EncoderChoice& choice) {
  cmd->add_option("--encoder", choice.name, "the encoder plugin")->capture_default_str();
  cmd->add_option("--param", choice.params,
                  "an encoder parameter, e.g. --param dim=256 (lithe plugins lists them); "
                  "repeatable")
      ->type_name("NAME=VALUE")
      ->allow_extra_args(false);  // one NAME=VALUE each, so texts may follow
}

std::unique_ptr<Encoder> make_encoder(Context& ctx, const EncoderChoice& choice) {
  const auto& lib = ctx.registry().get(Kind::Encoder, choice.name);
  return ctx.registry().make_encoder(
      choice.name, host::params_from_assignments(choice.params, lib.params(), lib.label()));
}

}  // namespace lithe::runner
