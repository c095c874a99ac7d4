#include "config.h"

#include "lithe/sdk/error.h"

namespace lithe::ppo {

namespace {

using C = Config;

// SB3's PPO arguments, in its order.
void declare_algorithm(ParamTable<C>& t) {
  const std::vector<std::string> schedules{"constant", "linear"};
  const std::vector<Schedule> schedule_values{Schedule::Constant, Schedule::Linear};
  t.add(param_float("learning_rate", 3e-4, "Adam step size (initial value when linear)", 0, 1),
        &C::learning_rate);
  t.add(param_string("lr_schedule", "constant",
                     "constant, or linear: decays to 0 over the budget as SB3's linear schedule",
                     schedules),
        &C::lr_schedule, schedule_values);
  t.add(param_int("n_steps", 2048, "steps per environment per rollout", 1), &C::n_steps);
  t.add(param_int("batch_size", 64, "minibatch size", 1), &C::batch_size);
  t.add(param_int("n_epochs", 10, "passes over each rollout", 1), &C::n_epochs);
  t.add(param_float("gamma", 0.99, "discount factor", 0, 1), &C::gamma);
  t.add(param_float("gae_lambda", 0.95, "GAE lambda", 0, 1), &C::gae_lambda);
  t.add(param_float("clip_range", 0.2, "PPO clipping of the probability ratio", 0), &C::clip_range);
  t.add(param_string("clip_range_schedule", "constant", "constant, or linear as learning_rate",
                     schedules),
        &C::clip_range_schedule, schedule_values);
  t.add(param_float("clip_range_vf", 0.0,
                    "clipping of the value around its old value (0 = none, SB3's null)", 0),
        &C::clip_range_vf);
  t.add(param_bool("normalize_advantage", true, "normalise advantages per minibatch"),
        &C::normalize_advantage);
  t.add(param_float("ent_coef", 0.0, "entropy bonus weight", 0), &C::ent_coef);
  t.add(param_float("vf_coef", 0.5, "value loss weight", 0), &C::vf_coef);
  t.add(param_float("max_grad_norm", 0.5, "global gradient norm clip", 0), &C::max_grad_norm);
  t.add(param_float("target_kl", 0.0,
                    "stop an update's epochs when approx_kl exceeds 1.5 x this (0 = never, SB3's "
                    "null)",
                    0),
        &C::target_kl);
  t.add(param_int("n_envs", 1, "environments stepped in lock-step", 1, 256), &C::n_envs);
  t.add(param_int("stats_window_size", 100, "episodes in rollout/ep_rew_mean", 1),
        &C::stats_window_size);
}

// The network, its input and its action heads.
void declare_network(ParamTable<C>& t) {
  t.add(param_int_list("net_arch", {}, "hidden widths of both pi and vf (overrides the two below)",
                       1),
        &C::net_arch);
  t.add(param_int_list("net_arch_pi", {64, 64}, "hidden widths of the actor", 1), &C::net_arch_pi);
  t.add(param_int_list("net_arch_vf", {64, 64}, "hidden widths of the critic", 1), &C::net_arch_vf);
  t.add(param_string("activation", "tanh", "hidden activation", {"tanh", "relu"}), &C::activation,
        {Activation::Tanh, Activation::Relu});
  t.add(param_bool("share_features", false, "actor and critic share their hidden layers"),
        &C::share_features);
  t.add(param_string("input", "auto", "first layer input: sparse when the encoder offers it (auto)",
                     {"auto", "dense", "sparse"}),
        &C::input, {Input::Auto, Input::Dense, Input::Sparse});
  t.add(param_string("observation", "concat",
                     "network input: the state and goal vectors concatenated, or summed",
                     {"concat", "sum"}),
        &C::observation, {Observe::Concat, Observe::Sum});
  t.add(param_string("object_head", "index",
                     "index: one logit per object slot (the paper); name: scores from the "
                     "encoder's vectors of the objects' names, so the whole actor transfers",
                     {"index", "name"}),
        &C::object_head, {ObjectHead::Index, ObjectHead::Name});
  t.add(param_string("action_head", "factored",
                     "factored: a primitive head and an object head (SB3's MultiDiscrete, the "
                     "paper); joint: one categorical over every (primitive, object) pair (SB3's "
                     "Discrete(P x O), as the proxy benchmark's SB3 run)",
                     {"factored", "joint"}),
        [](C& c, const ParamValue& v) { c.joint_action = std::get<std::string>(v) == "joint"; });
  t.add(param_bool("use_mask", false, "mask non-executable actions (false as in the paper)"),
        &C::use_mask);
  t.add(param_int("seed", 0, "seed of initialisation, sampling, minibatches and episode seeds", 0),
        &C::seed);
}

}  // namespace

const ParamTable<Config>& Config::table() {
  static const ParamTable<Config> t = [] {
    ParamTable<Config> table;
    declare_algorithm(table);
    declare_network(table);
    return table;
  }();
  return t;
}

Config::Config(const Params& p) : Config(table().read(p)) {
  if (share_features && net_arch.empty() && net_arch_vf != net_arch_pi)
    throw InvalidArgument(
        "ppo: share_features true needs net_arch_vf equal to net_arch_pi (or set net_arch)");
  if (pi().empty() || vf().empty())
    throw InvalidArgument("ppo: net_arch_pi and net_arch_vf need at least one hidden layer");
  if (joint_action && object_head == ObjectHead::Name)
    throw InvalidArgument(
        "ppo: action_head joint needs object_head index (a joint head has one logit per "
        "(primitive, object) pair, so it cannot score objects by name)");
}

}  // namespace lithe::ppo
