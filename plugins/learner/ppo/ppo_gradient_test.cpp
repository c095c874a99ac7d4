// Finite-difference checks of the ppo network's backward pass (every tensor of every layer,
// dense and sparse first layer, both object heads, the joint action head, shared and separate
// trunks) and of the
// whole PPO loss's gradient, in double precision.
#include <catch2/catch.hpp>
#include <random>

#include "loss.h"
#include "policy.h"

using namespace lithe::ppo;

namespace {

struct Case {
  bool sparse, share, name_head;
  Activation act;
  bool joint = false;  // one head over every (primitive, object) pair
};

Architecture small_arch(const Case& c) {
  Architecture a;
  a.input_dim = 9;
  a.pi = {6, 5};
  a.vf = c.share ? a.pi : std::vector<int32_t>{4};
  a.share_features = c.share;
  a.activation = c.act;
  a.n_primitives = 3;
  a.n_objects = 4;
  a.object_head = c.name_head ? ObjectHead::Name : ObjectHead::Index;
  a.name_dim = c.name_head ? 7 : 0;
  a.joint_action = c.joint;
  return a;
}

Batch<double> random_batch(bool sparse, int dim, int cols, std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);
  Batch<double> b;
  b.sparse = sparse;
  if (!sparse) {
    b.dense = Mat<double>::NullaryExpr(dim, cols, [&] { return n(rng); });
    return b;
  }
  b.clear_sparse();
  for (int c = 0; c < cols; ++c) {
    for (int i = 0; i < dim; ++i)
      if (rng() % 3 == 0) {
        b.index.push_back(static_cast<uint32_t>(i));
        b.value.push_back(n(rng));
      }
    b.start.push_back(static_cast<int64_t>(b.index.size()));
  }
  return b;
}

ActorCritic<double> random_net(const Architecture& a, std::mt19937_64& rng) {
  ActorCritic<double> net(a);
  std::normal_distribution<double> n(0, 0.5);
  for (double& p : net.params()) p = n(rng);  // not orthogonal: biases and heads non-zero too
  if (a.object_head == ObjectHead::Name)
    net.set_name_vectors(Mat<double>::NullaryExpr(a.name_dim, a.n_objects, [&] { return n(rng); }));
  return net;
}

// Central differences of f at every parameter against the analytic gradient.
template <class F>
void check_gradient(ActorCritic<double>& net, const Buffer<double>& analytic, F f) {
  for (const Tensor& t : net.tensors()) {
    double worst = 0;
    for (size_t i = t.offset; i < t.offset + t.size(); ++i) {
      const double keep = net.params()[i], h = 1e-6;
      net.params()[i] = keep + h;
      const double up = f();
      net.params()[i] = keep - h;
      const double down = f();
      net.params()[i] = keep;
      const double fd = (up - down) / (2 * h);
      worst = std::max(worst, std::abs(fd - analytic[i]) / std::max(1.0, std::abs(fd)));
    }
    INFO(t.name);
    CHECK(worst < 1e-6);
  }
}

const Case kCases[] = {
    {false, false, false, Activation::Tanh},       {true, false, false, Activation::Tanh},
    {false, true, false, Activation::Relu},        {true, true, true, Activation::Relu},
    {false, false, true, Activation::Tanh},        {true, false, true, Activation::Relu},
    {false, false, false, Activation::Tanh, true}, {true, true, false, Activation::Relu, true}};

}  // namespace

TEST_CASE("ppo network: backward matches finite differences for every tensor", "[ppo][gradient]") {
  std::mt19937_64 rng(1);
  for (const Case& c : kCases) {
    INFO("sparse " << c.sparse << " share " << c.share << " name " << c.name_head << " relu "
                   << (c.act == Activation::Relu) << " joint " << c.joint);
    const Architecture a = small_arch(c);
    ActorCritic<double> net = random_net(a, rng);
    const Batch<double> x = random_batch(c.sparse, a.input_dim, 5, rng);
    // A fixed random linear function of the outputs: its gradient is the output weights.
    std::normal_distribution<double> n(0, 1);
    OutputGrad<double> w;
    w.primitive_logits = Mat<double>::NullaryExpr(a.first_head_size(), 5, [&] { return n(rng); });
    w.object_logits =
        Mat<double>::NullaryExpr(c.joint ? 0 : a.n_objects, 5, [&] { return n(rng); });
    w.value = Row<double>::NullaryExpr(5, [&] { return n(rng); });
    auto f = [&] {
      Forward<double> out;
      net.forward(x, out);
      return (out.primitive_logits.array() * w.primitive_logits.array()).sum() +
             (out.object_logits.array() * w.object_logits.array()).sum() +
             (out.value.array() * w.value.array()).sum();
    };
    Forward<double> out;
    net.forward(x, out);
    Buffer<double> grad;
    net.backward(x, out, w, grad);
    check_gradient(net, grad, f);
  }
}

TEST_CASE("ppo network: the sparse first layer equals the dense one", "[ppo][gradient]") {
  std::mt19937_64 rng(2);
  const Architecture a = small_arch({true, false, false, Activation::Tanh});
  ActorCritic<double> net = random_net(a, rng);
  const Batch<double> sp = random_batch(true, a.input_dim, 4, rng);
  Batch<double> dn;
  dn.dense = Mat<double>::Zero(a.input_dim, 4);
  for (int c = 0; c < 4; ++c)
    for (int64_t k = sp.start[c]; k < sp.start[c + 1]; ++k)
      dn.dense(sp.index[static_cast<size_t>(k)], c) = sp.value[static_cast<size_t>(k)];
  Forward<double> fs, fd;
  net.forward(sp, fs);
  net.forward(dn, fd);
  CHECK((fs.primitive_logits - fd.primitive_logits).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((fs.value - fd.value).cwiseAbs().maxCoeff() < 1e-12);
  OutputGrad<double> g{Mat<double>::Ones(a.n_primitives, 4), Mat<double>::Ones(a.n_objects, 4),
                       Row<double>::Ones(4)};
  Buffer<double> gs, gd;
  net.backward(sp, fs, g, gs);
  net.backward(dn, fd, g, gd);
  double worst = 0;
  for (size_t i = 0; i < gs.size(); ++i) worst = std::max(worst, std::abs(gs[i] - gd[i]));
  CHECK(worst < 1e-12);
}

TEST_CASE("ppo loss: the whole loss's gradient matches finite differences", "[ppo][gradient]") {
  std::mt19937_64 rng(3);
  for (const Case& c : kCases) {
    for (int variant = 0; variant < 2; ++variant) {
      INFO("case sparse " << c.sparse << " share " << c.share << " name " << c.name_head
                          << " joint " << c.joint << " variant " << variant);
      const Architecture a = small_arch(c);
      ActorCritic<double> net = random_net(a, rng);
      const int B = 8;
      const Batch<double> x = random_batch(c.sparse, a.input_dim, B, rng);
      std::normal_distribution<double> n(0, 1);
      std::vector<int32_t> prim(B), obj(B);
      // the first head: primitives, or every pair with a joint head (then no object head)
      const int hp = a.first_head_size(), ho = c.joint ? 0 : a.n_objects;
      std::vector<double> old_lp(B), adv(B), ret(B), old_v(B), src(B * hp);
      std::vector<uint8_t> pm(B * hp, 1), om(B * ho + 1, 1);
      Forward<double> f0;
      net.forward(x, f0);
      std::vector<double> lp(hp), lo(ho + 1);
      for (int b = 0; b < B; ++b) {
        if (variant == 1) {  // masks: one primitive and one object forbidden, never the taken
          pm[b * hp + (b % hp)] = 0;
          if (ho) om[b * ho + (b % ho)] = 0;
        }
        prim[b] = (b + 1) % hp;
        obj[b] = ho ? (b + 1) % ho : 0;
        log_softmax<double>(f0.primitive_logits.col(b), variant ? &pm[b * hp] : nullptr, lp.data());
        if (ho)
          log_softmax<double>(f0.object_logits.col(b), variant ? &om[b * ho] : nullptr, lo.data());
        // old log-probs around the current ones, so some ratios fall outside the clip range
        old_lp[b] = lp[prim[b]] + (ho ? lo[obj[b]] : 0.0) + 0.3 * n(rng);
        adv[b] = n(rng);
        ret[b] = n(rng);
        old_v[b] = f0.value(b) + 0.5 * n(rng);
        double z = 0;
        for (int j = 0; j < hp; ++j) z += (src[b * hp + j] = std::exp(n(rng)));
        for (int j = 0; j < hp; ++j) src[b * hp + j] = std::log(src[b * hp + j] / z);
      }
      Minibatch<double> mb;
      mb.size = B;
      mb.primitive = prim.data();
      mb.object = obj.data();
      mb.old_log_prob = old_lp.data();
      mb.advantage = adv.data();
      mb.returns = ret.data();
      mb.old_value = old_v.data();
      if (variant == 1) {
        mb.primitive_mask = pm.data();
        mb.object_mask = ho ? om.data() : nullptr;
      }
      mb.source_primitive_log_prob = src.data();
      LossConfig cfg;
      cfg.ent_coef = 0.05;
      cfg.kl_coef = 0.3;
      cfg.clip_range_vf = variant == 1 ? 0.4 : 0.0;
      auto loss = [&] {
        Forward<double> f;
        net.forward(x, f);
        OutputGrad<double> g;
        return ppo_loss(f, mb, cfg, g).loss;
      };
      Forward<double> f;
      net.forward(x, f);
      OutputGrad<double> g;
      const LossStats st = ppo_loss(f, mb, cfg, g);
      CHECK(st.clip_fraction > 0);  // the clipped branch is exercised
      Buffer<double> grad;
      net.backward(x, f, g, grad);
      check_gradient(net, grad, loss);
    }
  }
}
