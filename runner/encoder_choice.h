// The encoder a command uses: --encoder NAME and --param NAME=VALUE, read strictly against the
// encoder's parameters (cache_size included: the host caches every encoder).
#ifndef LITHE_RUNNER_ENCODER_CHOICE_H_
#define LITHE_RUNNER_ENCODER_CHOICE_H_

#include <memory>
#include <string>
#include <vector>

#include "cli.h"
#include "lithe/sdk/encoder.h"

namespace lithe::runner {

struct EncoderChoice {
  std::string name = "hashing";
  std::vector<std::string> params;  // --param NAME=VALUE
};

void add_encoder_options(CLI::App* cmd, EncoderChoice& choice);
std::unique_ptr<Encoder> make_encoder(Context& ctx, const EncoderChoice& choice);

}  // namespace lithe::runner

#endif  // LITHE_RUNNER_ENCODER_CHOICE_H_
