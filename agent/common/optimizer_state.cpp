#include "agent/common/optimizer_state.h"

#include <string>

#include "core/error.h"

namespace mjnav::agent {
namespace {

// The key LibTorch's optimisers use for a parameter's state.
std::string StateKey(const torch::Tensor& param) {
  return c10::guts::to_string(param.unsafeGetTensorImpl());
}

// Every parameter of the optimiser with its stable name "g<group>p<index>".
template <typename Fn>
void ForEachParam(const torch::optim::Optimizer& optimizer, Fn fn) {
  const auto& groups = optimizer.param_groups();
  for (size_t g = 0; g < groups.size(); ++g)
    for (size_t i = 0; i < groups[g].params().size(); ++i)
      fn(groups[g].params()[i], "g" + std::to_string(g) + "p" + std::to_string(i));
}

}  // namespace

void SaveOptimizerState(const torch::optim::Optimizer& optimizer,
                        torch::serialize::OutputArchive& archive) {
  const auto& state = optimizer.state();
  ForEachParam(optimizer, [&](const torch::Tensor& param, const std::string& name) {
    auto it = state.find(StateKey(param));
    if (it == state.end()) return;  // no step taken with this parameter yet
    if (auto* adam = dynamic_cast<const torch::optim::AdamParamState*>(it->second.get())) {
      archive.write(name + ".step", torch::tensor(adam->step(), torch::kInt64));
      archive.write(name + ".exp_avg", adam->exp_avg(), /*is_buffer=*/true);
      archive.write(name + ".exp_avg_sq", adam->exp_avg_sq(), true);
      if (adam->max_exp_avg_sq().defined())
        archive.write(name + ".max_exp_avg_sq", adam->max_exp_avg_sq(), true);
    } else if (auto* sgd = dynamic_cast<const torch::optim::SGDParamState*>(it->second.get())) {
      if (sgd->momentum_buffer().defined())
        archive.write(name + ".momentum_buffer", sgd->momentum_buffer(), true);
    } else {
      MJNAV_FAIL("checkpoint: optimiser state of an unsupported optimiser");
    }
  });
}

void LoadOptimizerState(torch::optim::Optimizer& optimizer,
                        torch::serialize::InputArchive& archive) {
  const bool adam = dynamic_cast<torch::optim::Adam*>(&optimizer) != nullptr;
  auto& state = optimizer.state();
  ForEachParam(optimizer, [&](const torch::Tensor& param, const std::string& name) {
    auto read = [&](const std::string& key, torch::Tensor& out) {
      c10::IValue v;
      if (!archive.try_read(name + key, v) || !v.isTensor()) return false;
      out = v.toTensor().to(param.device());
      return true;
    };
    torch::Tensor a, b, c;
    if (adam) {
      torch::Tensor step;
      if (!read(".step", step)) return;
      MJNAV_CHECK(read(".exp_avg", a) && read(".exp_avg_sq", b) && a.sizes() == param.sizes() &&
                      b.sizes() == param.sizes(),
                  "checkpoint: Adam state of parameter " << name << " is incomplete");
      auto s = std::make_unique<torch::optim::AdamParamState>();
      s->step(step.item<int64_t>());
      s->exp_avg(a);
      s->exp_avg_sq(b);
      if (read(".max_exp_avg_sq", c)) s->max_exp_avg_sq(c);
      state[StateKey(param)] = std::move(s);
    } else if (read(".momentum_buffer", a)) {
      MJNAV_CHECK(a.sizes() == param.sizes(),
                  "checkpoint: momentum of parameter " << name << " has another shape");
      auto s = std::make_unique<torch::optim::SGDParamState>();
      s->momentum_buffer(a);
      state[StateKey(param)] = std::move(s);
    }
  });
}

}  // namespace mjnav::agent
