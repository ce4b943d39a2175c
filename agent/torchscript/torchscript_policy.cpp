#include "agent/torchscript/torchscript_policy.h"

#include <sys/resource.h>

#include <cstdio>
#include <functional>

#include <torch/script.h>

#include "agent/common/device.h"
#include "agent/common/training_samples.h"
#include "agent/torchscript/torchscript_wire.h"
#include "benchmark/task_sampler.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/sanitizers.h"
#include "dataset/native_format.h"

namespace mjnav::agent {

namespace {

/// The views of every state as the contract has them: depth in metres, RGB 0..255, [S, C, H, W].
torch::Tensor RawViews(const dataset::Dataset& d, const std::string& modality, const std::string& where) {
  const bool rgb = modality != "depth", depth = modality != "rgb";
  MJNAV_CHECK(d.views.count == d.num_states(), where << ": holds no views; a TorchScript agent needs rendered images");
  MJNAV_CHECK(!rgb || d.modalities.rgb, where << ": has no rgb views; the module takes " << modality);
  MJNAV_CHECK(!depth || d.modalities.depth, where << ": has no depth views; the module takes " << modality);
  const int64_t s = d.num_states(), h = d.height, w = d.width;
  std::vector<torch::Tensor> parts;
  if (rgb)
    parts.push_back(torch::from_blob(const_cast<uint8_t*>(d.views.rgb.data()), {s, h, w, 3}, torch::kUInt8)
                        .permute({0, 3, 1, 2})
                        .to(torch::kFloat));
  if (depth)
    parts.push_back(torch::from_blob(const_cast<float*>(d.views.depth.data()), {s, 1, h, w}, torch::kFloat).clone());
  return torch::cat(parts, 1).contiguous();
}

/// The last line of a TorchScript error that says what went wrong, after its tracebacks.
std::string LastLine(const std::string& text) {
  size_t end = text.find_last_not_of("\n ");
  if (end == std::string::npos) return text;
  const size_t start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1, end + 1 - (start == std::string::npos ? 0 : start + 1));
}

/// The module in this process: what `mjnav torchscript-serve` runs (bench talks to it through
/// agent/torchscript_process.cpp).
class TorchScriptModel : public benchmark::Policy {
 public:
  TorchScriptModel(const std::filesystem::path& file, const std::vector<std::filesystem::path>& files,
                    const std::string& device)
      : file_(file.string()), device_(DeviceNamed(device)) {
    MJNAV_CHECK(std::filesystem::is_regular_file(file), file_ << ": no such file (a TorchScript module, torch.jit.save)");
    try {
      module_ = torch::jit::load(file_, device_);
    } catch (const c10::Error& e) {
      MJNAV_FAIL(file_ << ": not a TorchScript module (" << e.what_without_backtrace() << ")");
    }
    module_.eval();
    modality_ = Text("mjnav_modality", "depth");
    MJNAV_CHECK(modality_ == "depth" || modality_ == "rgb" || modality_ == "rgbd",
                file_ << ": mjnav_modality: '" << modality_ << "' (expected depth, rgb or rgbd)");
    const int64_t views = Number("mjnav_views", 1);
    MJNAV_CHECK(views >= 1 && views <= 12, file_ << ": mjnav_views: " << views << " is out of range [1, 12]");
    views_ = int(views);
    goal_ = Text("mjnav_goal", "view");
    MJNAV_CHECK(goal_ == "view" || goal_ == "label", file_ << ": mjnav_goal: '" << goal_ << "' (expected view or label)");
    name_ = Text("mjnav_name", file.stem().string());
    MJNAV_CHECK(!name_.empty() && name_.size() <= 200, file_ << ": mjnav_name: empty or longer than 200 characters");
    stochastic_ = Flag("mjnav_stochastic", false);
    std::vector<torch::Tensor> images;
    int64_t rows = 0;
    for (const auto& f : files) {
      dataset::Dataset d = dataset::ReadDataset(f);
      CheckModelViews(d, views_, file_ + ": mjnav_views: " + f.string());
      images.push_back(RawViews(d, modality_, f.string()));
      offset_.push_back(rows);
      node_views_.push_back(AllNodeViews(d, views_, rows));
      rows += d.num_states();
    }
    if (images.empty()) return;
    images_ = torch::cat(images, 0).to(device_);
  }

  std::string goal() const { return goal_; }
  /// Each attribute as run, and whether the module set it or the default was taken.
  std::string contract() const {
    std::string s;
    for (const auto& c : contract_) s += (s.empty() ? "" : ", ") + c;
    return s;
  }

  std::string name() const override { return name_; }
  bool stochastic() const override { return stochastic_; }
  bool semantic_goals() const override { return goal_ == "label"; }
  bool view_goals() const override { return goal_ == "view"; }

  std::vector<benchmark::ActionProbabilities> Act(const std::vector<benchmark::PolicyQuery>& queries) override {
    torch::NoGradGuard no_grad;
    const int64_t b = int64_t(queries.size()), k = views_;
    std::vector<benchmark::ActionProbabilities> out(static_cast<size_t>(b));
    if (b == 0) return out;
    const int64_t labels = int64_t(benchmark::SemanticCategories().size());
    std::vector<int64_t> view_rows, goal_rows, prev;  // rows of images_
    std::vector<float> one_hot(size_t(goal_ == "label" ? b * labels : 0), 0.f);
    for (int64_t i = 0; i < b; ++i) {
      const auto& q = queries[size_t(i)];
      MJNAV_CHECK(q.scene >= 0 && q.scene < int(node_views_.size()), "policy: scene " << q.scene << " out of range");
      const auto& nv = node_views_[size_t(q.scene)];
      view_rows.insert(view_rows.end(), nv.begin() + q.state * k, nv.begin() + (q.state + 1) * k);
      if (goal_ == "label") {
        MJNAV_CHECK(q.goal_label >= 0 && q.goal_label < labels,
                    name_ << ": takes a category label as the goal (mjnav_goal label), not a target view");
        one_hot[size_t(i * labels + q.goal_label)] = 1;
      } else {
        MJNAV_CHECK(q.goal_label < 0, name_ << ": takes target views as goals (mjnav_goal view), not category labels");
        goal_rows.push_back(offset_[size_t(q.scene)] + q.target);
      }
      prev.push_back(q.prev_action);
    }
    auto gather = [&](const std::vector<int64_t>& rows) {
      return images_.index_select(0, torch::tensor(rows, torch::kLong).to(device_));
    };
    torch::Tensor views = gather(view_rows);
    views = views.reshape({b, k, views.size(1), views.size(2), views.size(3)});
    torch::Tensor goal = goal_ == "label" ? torch::from_blob(one_hot.data(), {b, labels}).clone().to(device_)
                                          : gather(goal_rows);
    torch::Tensor logits;
    try {
      c10::IValue result = module_.forward({views, goal, torch::tensor(prev, torch::kLong).to(device_)});
      MJNAV_CHECK(result.isTensor(), file_ << ": forward returned a " << result.tagKind() << ", not a tensor of logits");
      logits = result.toTensor();
    } catch (const Error&) {
      throw;
    } catch (const c10::Error& e) {
      MJNAV_FAIL(file_ << ": forward failed on the documented inputs (" << LastLine(e.what_without_backtrace()) << ")");
    } catch (const std::exception& e) {  // TorchScript's own (a `raise`, an index out of range)
      MJNAV_FAIL(file_ << ": forward failed on the documented inputs (" << LastLine(e.what()) << ")");
    }
    MJNAV_CHECK(logits.dim() == 2 && logits.size(0) == b && logits.size(1) == kNumActions,
                file_ << ": forward returned " << logits.sizes() << ", expected [" << b << ", 7] action logits");
    torch::Tensor p = torch::softmax(logits.to(torch::kCPU).to(torch::kFloat), 1).contiguous();
    MJNAV_CHECK(torch::isfinite(p).all().item<bool>(), file_ << ": forward returned logits that are not finite");
    const float* data = p.data_ptr<float>();
    for (int64_t i = 0; i < b; ++i) std::copy(data + 7 * i, data + 7 * i + 7, out[size_t(i)].begin());
    return out;
  }

 private:
  c10::IValue Attribute(const char* key) {
    return module_.hasattr(key) ? module_.attr(key) : c10::IValue();
  }
  void Note(const char* key, const std::string& value, bool given) {
    contract_.push_back(std::string(key) + " " + value + (given ? "" : " (default: the module does not set it)"));
  }
  std::string Text(const char* key, const std::string& fallback) {
    c10::IValue v = Attribute(key);
    if (v.isNone()) return Note(key, "'" + fallback + "'", false), fallback;
    MJNAV_CHECK(v.isString(), file_ << ": " << key << ": not a string");
    Note(key, "'" + v.toStringRef() + "'", true);
    return v.toStringRef();
  }
  int64_t Number(const char* key, int64_t fallback) {
    c10::IValue v = Attribute(key);
    if (v.isNone()) return Note(key, std::to_string(fallback), false), fallback;
    MJNAV_CHECK(v.isInt(), file_ << ": " << key << ": not an integer");
    Note(key, std::to_string(v.toInt()), true);
    return v.toInt();
  }
  bool Flag(const char* key, bool fallback) {
    c10::IValue v = Attribute(key);
    if (v.isNone()) return Note(key, fallback ? "true" : "false", false), fallback;
    MJNAV_CHECK(v.isBool(), file_ << ": " << key << ": not a bool");
    Note(key, v.toBool() ? "true" : "false", true);
    return v.toBool();
  }

  std::string file_;
  torch::Device device_;
  torch::jit::script::Module module_;
  std::string modality_, goal_, name_;
  std::vector<std::string> contract_;
  int views_ = 1;
  bool stochastic_ = false;
  torch::Tensor images_;                             // every scene's states, one after another: [sum S, C, H, W]
  std::vector<int64_t> offset_;                      // per scene: its first row of images_
  std::vector<std::vector<int64_t>> node_views_;     // per scene: K rows of images_ per state
};

}  // namespace

int ServeTorchScript(const std::filesystem::path& module_file, const std::vector<std::filesystem::path>& dataset_files,
                     const std::string& device, double memory_gb) {
  using namespace wire;
  // The module may allocate without bound (or be a zip that inflates to gigabytes): capped here.
  if (!kUnderAddressSanitizer) {
    const rlimit cap = {rlim_t(memory_gb * double(1ull << 30)), rlim_t(memory_gb * double(1ull << 30))};
    ::setrlimit(RLIMIT_AS, &cap);
  }
  const auto fail = [](const std::string& text) {
    WriteFrame(kAnswerFd, kFailed, text.substr(0, kMaxErrorBytes));
    return 1;
  };
  const auto out_of_memory = [&](const std::string& what) {
    char gb[32];
    std::snprintf(gb, sizeof gb, "%g", memory_gb);
    return fail(module_file.string() + ": " + what + " needs more than the " + gb +
                " GB the agent may take (--agent-memory-gb)");
  };
  // Runs `work`; its failure becomes the error answer (running out of memory named as the cap).
  const auto guarded = [&](const char* what, const std::function<void()>& work) {
    try {
      work();
      return 0;
    } catch (const std::bad_alloc&) {
      return out_of_memory(what);
    } catch (const std::exception& e) {
      const std::string text = e.what();
      if (text.find("alloc") != std::string::npos && text.find("memory") != std::string::npos) return out_of_memory(what);
      return fail(text);
    }
  };
  std::unique_ptr<TorchScriptModel> model;
  if (const int status = guarded("loading it", [&] {
        model = std::make_unique<TorchScriptModel>(module_file, dataset_files, device);
      }))
    return status;
  const Json ready = {{"name", model->name()}, {"stochastic", model->stochastic()}, {"goal", model->goal()},
                      {"contract", model->contract()}};
  if (!WriteFrame(kAnswerFd, kDone, ready.dump())) return 1;
  constexpr size_t kMaxQueries = 1 << 20;
  while (true) {
    uint8_t status = 0;
    std::string body, why;
    if (!ReadFrame(kQueryFd, kMaxQueries * 28, nullptr, status, body, why)) return why == "closed" ? 0 : 1;
    std::vector<benchmark::PolicyQuery> queries;
    if (!DecodeQueries(body, queries)) return fail(module_file.string() + ": a malformed query");
    std::vector<benchmark::ActionProbabilities> answers;
    if (const int failed = guarded("a call", [&] { answers = model->Act(queries); })) return failed;
    if (!WriteFrame(kAnswerFd, kDone, EncodeAnswers(answers))) return 1;
  }
}

}  // namespace mjnav::agent
