// NeoNav's model: shapes for every preset and K, the KL against its closed form, the loss
// falling, seeded reproducibility, and a save/load round trip.

#include <catch2/catch.hpp>

#include <sstream>

#include "agent/neonav/neonav_model.h"

namespace mjnav::agent {
namespace {

struct Batch {
  torch::Tensor views, target, prev, action, next, optimal;
};

Batch RandomBatch(const ModelConfig& c, int b) {
  Batch x;
  x.views = torch::rand({b, c.views, c.feature});
  x.target = torch::rand({b, c.feature});
  x.prev = torch::zeros({b, 7});
  x.action = torch::zeros({b, 7});
  x.optimal = torch::zeros({b, 7});
  for (int i = 0; i < b; ++i) {
    x.prev[i][i % 7] = 1;
    x.action[i][(i * 3) % 7] = 1;
    x.optimal[i][(i * 3) % 7] = 1;
    x.optimal[i][(i * 5) % 7] = 1;
  }
  x.next = torch::rand({b, c.feature});
  return x;
}

TEST_CASE("shapes for every preset and K", "[torch]") {
  torch::NoGradGuard no_grad;
  for (const char* preset : {"cpu", "paper"}) {
    for (int k : {1, 4, 6}) {
      ModelConfig c = ModelConfig::Preset(preset);
      c.views = k;
      Encoder encoder(c.encoder, c.in_channels, c.feature);
      encoder->eval();
      torch::Tensor f = encoder->forward(torch::rand({3, c.in_channels, 64, 64}));
      CHECK(f.sizes() == torch::IntArrayRef({3, c.feature}));
      NeoNavHeads heads(c);
      Batch x = RandomBatch(c, 3);
      auto out = heads->forward(x.views, x.target, x.prev, x.action, true);
      CHECK(out.logits.sizes() == torch::IntArrayRef({3, 7}));
      CHECK(out.mu_q.sizes() == torch::IntArrayRef({3, c.latent}));
      CHECK(out.neo_feature.sizes() == torch::IntArrayRef({3, c.feature}));
      torch::Tensor p = heads->Act(x.views, x.target, x.prev);
      CHECK(p.sum(1).allclose(torch::ones({3})));
    }
  }
  ModelConfig rgbd = ModelConfig::Preset("cpu");
  rgbd.in_channels = 5;
  rgbd.pixel_decoder = true;
  NeoNavHeads heads(rgbd);
  Batch x = RandomBatch(rgbd, 2);
  auto out = heads->forward(x.views, x.target, x.prev, x.action, true);
  CHECK(out.image.sizes() == torch::IntArrayRef({2, 5, 64, 64}));
}

TEST_CASE("the KL term equals the closed form and stays finite in 400 dimensions", "[torch]") {
  torch::Tensor mu_q = torch::tensor({{0.5, -1.0}}), lv_q = torch::tensor({{std::log(0.25), std::log(2.0)}});
  torch::Tensor mu_p = torch::tensor({{0.0, 1.0}}), lv_p = torch::tensor({{0.0, std::log(0.5)}});
  // Per dimension: log(s_p / s_q) + (s_q^2 + (m_q - m_p)^2) / (2 s_p^2) - 1/2.
  auto dim = [](double mq, double vq, double mp, double vp) {
    return 0.5 * std::log(vp / vq) + (vq + (mq - mp) * (mq - mp)) / (2 * vp) - 0.5;
  };
  double expected = dim(0.5, 0.25, 0.0, 1.0) + dim(-1.0, 2.0, 1.0, 0.5);
  CHECK(GaussianKl(mu_q, lv_q, mu_p, lv_p).item<double>() == Approx(expected).epsilon(1e-5));
  // Variances whose product over 400 dimensions under- or overflows float32.
  torch::Tensor big = torch::full({1, 400}, 3.0), small = torch::full({1, 400}, -3.0);
  double kl = GaussianKl(torch::zeros({1, 400}), small, torch::zeros({1, 400}), big).item<double>();
  CHECK(std::isfinite(kl));
  CHECK(kl == Approx(400 * 0.5 * (6.0 + std::exp(-6.0) - 1)).epsilon(1e-4));
}

TEST_CASE("the multi-hot cross-entropy rewards probability on any optimal action", "[torch]") {
  torch::Tensor logits = torch::tensor({{2.0, 2.0, -10.0, -10.0, -10.0, -10.0, -10.0}});
  torch::Tensor both = torch::tensor({{1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0}});
  torch::Tensor one = torch::tensor({{1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}});
  CHECK(MultiHotCrossEntropy(logits, both).item<double>() == Approx(0.0).margin(1e-3));
  CHECK(MultiHotCrossEntropy(logits, one).item<double>() == Approx(std::log(2.0)).margin(1e-3));
}

TEST_CASE("the loss falls when training the heads", "[torch]") {
  torch::manual_seed(1);
  ModelConfig c = ModelConfig::Preset("cpu");
  NeoNavHeads heads(c);
  Batch x = RandomBatch(c, 32);
  torch::optim::Adam opt(heads->parameters(), torch::optim::AdamOptions(1e-3));
  double first = 0, last = 0;
  for (int step = 0; step < 60; ++step) {
    auto out = heads->forward(x.views, x.target, x.prev, x.action, true);
    LossTerms loss = NeoNavLoss(c, out, x.next, x.optimal);
    opt.zero_grad();
    loss.total.backward();
    opt.step();
    if (step == 0) first = loss.total.item<double>();
    last = loss.total.item<double>();
  }
  CHECK(last < 0.5 * first);
}

TEST_CASE("ablations: NoGen has no KL, NoMoP a standard normal prior", "[torch]") {
  ModelConfig nogen = ModelConfig::Preset("cpu");
  nogen.generate = false;
  NeoNavHeads a(nogen);
  Batch x = RandomBatch(nogen, 4);
  auto out = a->forward(x.views, x.target, x.prev, x.action, true);
  auto again = a->forward(x.views, x.target, x.prev, x.action, true);
  CHECK(out.neo_feature.equal(again.neo_feature));  // no sampling
  CHECK(NeoNavLoss(nogen, out, x.next, x.optimal).kl.item<double>() == 0.0);
  ModelConfig nomop = ModelConfig::Preset("cpu");
  nomop.prior = "standard";
  NeoNavHeads b(nomop);
  auto out_b = b->forward(x.views, x.target, x.prev, x.action, true);
  CHECK(out_b.mu_p.abs().sum().item<double>() == 0.0);
  CHECK(out_b.logvar_p.abs().sum().item<double>() == 0.0);
}

TEST_CASE("the same seed gives the same weights, and save/load gives the same outputs", "[torch]") {
  auto train = [](uint64_t seed) {
    torch::manual_seed(seed);
    ModelConfig c = ModelConfig::Preset("cpu");
    NeoNavHeads heads(c);
    Batch x = RandomBatch(c, 8);
    torch::optim::SGD opt(heads->parameters(), torch::optim::SGDOptions(1e-3).momentum(0.9));
    for (int step = 0; step < 5; ++step) {
      LossTerms loss = NeoNavLoss(c, heads->forward(x.views, x.target, x.prev, x.action, true), x.next, x.optimal);
      opt.zero_grad();
      loss.total.backward();
      opt.step();
    }
    return heads;
  };
  NeoNavHeads a = train(7), b = train(7);
  auto pa = a->parameters(), pb = b->parameters();
  REQUIRE(pa.size() == pb.size());
  for (size_t i = 0; i < pa.size(); ++i) CHECK(pa[i].equal(pb[i]));

  std::stringstream buffer;
  torch::serialize::OutputArchive out;
  a->save(out);
  out.save_to(buffer);
  NeoNavHeads c(ModelConfig::Preset("cpu"));
  torch::serialize::InputArchive in;
  in.load_from(buffer);
  c->load(in);
  Batch x = RandomBatch(a->config(), 4);
  CHECK(a->Act(x.views, x.target, x.prev).equal(c->Act(x.views, x.target, x.prev)));
}

}  // namespace
}  // namespace mjnav::agent
