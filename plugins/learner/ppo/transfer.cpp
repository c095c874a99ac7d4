#include "transfer.h"

#include <algorithm>

#include "lithe/sdk/error.h"
#include "lithe/sdk/param_table.h"

namespace lithe::ppo {

namespace {

const ParamTable<TransferOptions>& options_table() {
  using T = TransferOptions;
  static const ParamTable<T> table = [] {
    ParamTable<T> t;
    t.add(param_bool("keep_primitive_head", false,
                     "also copy the primitive head (its size never changes)"),
          &T::keep_primitive_head);
    t.add(param_bool("reset_value_head", false,
                     "initialise the value head afresh instead of copying it"),
          &T::reset_value_head);
    t.add(
        param_int(
            "freeze_trunk_updates", 0,
            "the copied hidden layers do not change during the first K updates (linear probe, then "
            "fine-tune)",
            0),
        &T::freeze_trunk_updates);
    t.add(param_int("critic_warmup_updates", 0,
                    "only the critic learns during the first K updates (actor trunk and heads "
                    "fixed, shared "
                    "trunk too), as PIRLNav before fine-tuning its actor",
                    0),
          &T::critic_warmup_updates);
    t.add(
        param_float(
            "kl_to_source", 0.0,
            "weight beta of KL(source || policy) over the primitive head's unmasked distributions, "
            "added to the loss",
            0),
        &T::kl_to_source);
    t.add(param_float("kl_decay", 1.0, "beta is multiplied by this after every update", 0, 1),
          &T::kl_decay);
    t.add(param_float("learning_rate", 0.0,
                      "learning rate of the fine-tuning (0 = the learner's own)", 0, 1),
          &T::learning_rate);
    return t;
  }();
  return table;
}

const char* name_of(ObjectHead h) { return h == ObjectHead::Name ? "name" : "index"; }
const char* yes_no(bool b) { return b ? "true" : "false"; }

// Where the source and target networks must agree for their weights to carry over.
void check_compatible(const LearnerState& source, const LearnerState& target,
                      const std::string& path) {
  const Architecture& s = source.policy->arch();
  const Architecture& t = target.policy->arch();
  auto mismatch = [&](const std::string& what, const std::string& src, const std::string& dst) {
    throw InvalidArgument(path + ": cannot transfer: the source has " + what + " " + src +
                          ", this learner " + dst);
  };
  if (s.input_dim != t.input_dim)
    mismatch("input dimension", std::to_string(s.input_dim),
             std::to_string(t.input_dim) + " (another encoder or observation setting)");
  if (source.encoder_fingerprint != target.encoder_fingerprint)
    mismatch("an encoder with fingerprint", std::to_string(source.encoder_fingerprint),
             "another encoder configuration");
  if (s.pi != t.pi) mismatch("net_arch_pi", widths_text(s.pi), widths_text(t.pi));
  if (s.vf != t.vf && !t.share_features)
    mismatch("net_arch_vf", widths_text(s.vf), widths_text(t.vf));
  if (s.share_features != t.share_features)
    mismatch("share_features", yes_no(s.share_features), yes_no(t.share_features));
  if (s.activation != t.activation) mismatch("another activation", "", "");
  if (s.object_head != t.object_head)
    mismatch("object_head", name_of(s.object_head), name_of(t.object_head));
  if (s.joint_action != t.joint_action)
    mismatch("action_head", s.joint_action ? "joint" : "factored",
             t.joint_action ? "joint" : "factored");
  if (s.n_primitives != t.n_primitives)
    mismatch("primitives", std::to_string(s.n_primitives), std::to_string(t.n_primitives));
}

}  // namespace

std::vector<ParamSpec> TransferOptions::specs() { return options_table().specs(); }

TransferOptions TransferOptions::from_params(const Params& checked) {
  return options_table().read(checked);
}

TransferOptions transfer_options(const Params& options, const Config& cfg) {
  const TransferOptions o = TransferOptions::from_params(
      Params::checked(TransferOptions::specs(), options, "ppo init_from"));
  if (cfg.joint_action && (o.keep_primitive_head || o.kl_to_source > 0))
    throw InvalidArgument(
        "ppo init_from: keep_primitive_head and kl_to_source need action_head factored (a joint "
        "head has no primitive head)");
  return o;
}

void ready_source(ActorCritic<float>& source) {
  const Architecture& a = source.arch();
  if (a.object_head == ObjectHead::Name) source.set_name_vectors(Mat<float>::Zero(a.name_dim, 1));
}

// The paper's rule: copy every weight but the actor's output layer (sized for the target's
// actions and initialised afresh); Adam starts over. Options change what is copied.
void apply_transfer(const LearnerState& source, const std::string& path,
                    const TransferOptions& options, LearnerState& target) {
  check_compatible(source, target, path);
  ActorCritic<float>& net = *target.policy;
  const ActorCritic<float>& src = *source.policy;
  const auto& st = src.tensors();
  for (const Tensor& tt : net.tensors()) {
    const bool copy = tt.role == Role::PrimitiveHead ? options.keep_primitive_head
                      : tt.role == Role::ObjectHead  ? net.arch().object_head == ObjectHead::Name
                      : tt.role == Role::ValueHead   ? !options.reset_value_head
                      : tt.role == Role::ActionHead  ? false  // sized for the target's actions
                                                     : true;
    if (!copy) continue;
    auto it =
        std::find_if(st.begin(), st.end(), [&](const Tensor& x) { return x.name == tt.name; });
    if (it == st.end() || it->size() != tt.size())
      throw InvalidArgument(path + ": cannot transfer: the source has no tensor of the shape of " +
                            tt.name + ", this learner needs");
    std::copy_n(src.params().begin() + static_cast<long>(it->offset), tt.size(),
                net.params().begin() + static_cast<long>(tt.offset));
  }
  target.source.reset();
  if (options.kl_to_source > 0) {
    target.source.emplace(src.arch());
    target.source->params() = src.params();
    ready_source(*target.source);
  }
  target.transferred = true;
  target.transfer = options;
  target.updates_since_transfer = 0;
}

}  // namespace lithe::ppo
