#include "bench/bench_train.h"

#include <chrono>
#include <cstdio>
#include <functional>

#include "agent/neonav/neonav_model.h"

namespace mjnav::bench {

using namespace mjnav::agent;

namespace {

/// Calls `step` until `seconds` have passed (at least once, after one warm-up call); returns
/// calls per second.
double Rate(double seconds, const std::function<void()>& step) {
  step();
  auto t0 = std::chrono::steady_clock::now();
  int n = 0;
  double elapsed = 0;
  do {
    step();
    ++n;
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } while (elapsed < seconds);
  return n / elapsed;
}

}  // namespace

void BenchTrain(const BenchTrainOptions& o) {
  torch::manual_seed(0);
  {
    torch::Tensor a = torch::rand({2048, 2048}), b = torch::rand({2048, 2048});
    double mm = Rate(o.seconds / 2, [&] { torch::mm(a, b); });
    torch::Tensor x = torch::rand({64, 5120}), w = torch::rand({5120, 5120});
    double thin = Rate(o.seconds / 2, [&] { torch::mm(x, w); });
    std::printf("torch intra-op threads %d; sgemm 2048^3 %.0f GFLOP/s, 64x5120x5120 %.0f GFLOP/s\n",
                torch::get_num_threads(), mm * 2 * 2048.0 * 2048 * 2048 / 1e9, thin * 2 * 64.0 * 5120 * 5120 / 1e9);
  }
  for (const char* preset : {"cpu", "paper"}) {
    if (o.preset != "all" && o.preset != preset) continue;
    ModelConfig c = ModelConfig::Preset(preset);
    Encoder encoder(c.encoder, c.in_channels, c.feature);
    NeoNavHeads heads(c);
    const int64_t b = o.batch, k = c.views;
    torch::Tensor optimal = torch::zeros({b, 7});
    optimal.select(1, 0).fill_(1);
    torch::Tensor prev = torch::zeros({b, 7}), action = optimal.clone();

    // Stage 1: encoder + classifier on (front, true next) image pairs, SGD.
    const int64_t b1 = c.encoder == "resnet50" ? 8 : b;
    std::vector<torch::Tensor> p1 = encoder->parameters();
    for (auto& t : heads->parameters()) p1.push_back(t);
    torch::optim::SGD sgd1(p1, torch::optim::SGDOptions(1e-4).momentum(0.9));
    torch::Tensor images = torch::rand({2 * b1, c.in_channels, 64, 64});
    encoder->train();
    double s1 = Rate(o.seconds, [&] {
      torch::Tensor f = encoder->forward(images);
      torch::Tensor logits = heads->ClassifyWithNext(f.narrow(0, 0, b1), f.narrow(0, b1, b1), prev.narrow(0, 0, b1));
      torch::Tensor loss = MultiHotCrossEntropy(logits, optimal.narrow(0, 0, b1)).mean();
      sgd1.zero_grad();
      loss.backward();
      sgd1.step();
    });
    std::printf("%-5s stage 1: %.0f images/s (batch %lld pairs)\n", preset, s1 * 2 * b1, static_cast<long long>(b1));

    // Stage 2 on cached features, against computing the features with the encoder each step.
    torch::Tensor views = torch::rand({b, k, c.feature}), target = torch::rand({b, c.feature}),
                  next = torch::rand({b, c.feature});
    torch::optim::SGD sgd2(heads->parameters(), torch::optim::SGDOptions(1e-5).momentum(0.9));
    heads->train();
    auto heads_step = [&](torch::Tensor v, torch::Tensor t, torch::Tensor n) {
      auto out = heads->forward(v, t, prev, action, true);
      LossTerms loss = NeoNavLoss(c, out, n, optimal);
      sgd2.zero_grad();
      loss.total.backward();
      sgd2.step();
    };
    double s2 = Rate(o.seconds, [&] { heads_step(views, target, next); }) * b;
    const int64_t b_img = c.encoder == "resnet50" ? 2 : 16;  // samples whose (K + 2) images are encoded
    torch::Tensor raw = torch::rand({b_img * (k + 2), c.in_channels, 64, 64});
    double uncached = 0;
    {
      torch::NoGradGuard no_grad;
      encoder->eval();
      uncached = Rate(o.seconds, [&] { encoder->forward(raw); }) * b_img;
    }
    std::printf("%-5s stage 2: %.0f samples/s on cached features; encoding each sample's %lld images "
                "instead: %.0f samples/s at best (ratio %.1f)\n",
                preset, s2, static_cast<long long>(k + 2), uncached, s2 / uncached);

    // Batched inference against one decision at a time.
    torch::NoGradGuard no_grad;
    heads->eval();
    const int64_t big = 1024;
    torch::Tensor bv = torch::rand({big, k, c.feature}), bt = torch::rand({big, c.feature}),
                  bp = torch::zeros({big, 7});
    double batched = Rate(o.seconds, [&] { heads->Act(bv, bt, bp); }) * big;
    double single = Rate(o.seconds, [&] { heads->Act(bv.narrow(0, 0, 1), bt.narrow(0, 0, 1), bp.narrow(0, 0, 1)); });
    std::printf("%-5s inference: %.0f decisions/s batched by %lld, %.0f one at a time (ratio %.1f)\n", preset,
                batched, static_cast<long long>(big), single, batched / single);
  }
}

}  // namespace mjnav::bench
