#include "core/ranks.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <random>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_io.h"
#include "core/rank_store.h"

namespace mjnav {

Environment RankEnvironment() {
  return ReadEnvironment({"RANK", "WORLD_SIZE", "MASTER_ADDR", "MASTER_PORT", "SLURM_PROCID", "SLURM_NTASKS",
                          "SLURM_STEP_NODELIST", "SLURM_JOB_NODELIST", "SLURM_JOB_ID", "SLURM_STEP_ID"});
}

std::string FirstSlurmHost(const std::string& nodelist) {
  // The first entry: up to a comma outside brackets.
  std::string first;
  int depth = 0;
  for (char c : nodelist) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == ',' && depth == 0) break;
    first += c;
  }
  const size_t open = first.find('[');
  if (open == std::string::npos) return first;
  const size_t close = first.find(']', open);
  MJNAV_CHECK(close != std::string::npos, "node list " << nodelist << ": unclosed '['");
  // The first number (or range start) inside the brackets, zero padding kept.
  std::string inside = first.substr(open + 1, close - open - 1);
  const size_t end = inside.find_first_of(",-");
  const std::string start = inside.substr(0, end);
  MJNAV_CHECK(!start.empty(), "node list " << nodelist << ": empty range");
  return first.substr(0, open) + start + first.substr(close + 1);
}

RankInfo ResolveRanks(const Environment& env) {
  RankInfo info;
  const bool torch_vars = env.count("RANK") || env.count("WORLD_SIZE");
  if (torch_vars) {
    MJNAV_CHECK(env.count("RANK") && env.count("WORLD_SIZE"),
                (env.count("RANK") ? "RANK" : "WORLD_SIZE") << " is set without " << (env.count("RANK") ? "WORLD_SIZE" : "RANK")
                                                            << ": give both (or neither) for data-parallel training");
    info.world = int(EnvironmentNumber(env, "WORLD_SIZE", 1, 4096));
    info.rank = int(EnvironmentNumber(env, "RANK", 0, 4095));
    MJNAV_CHECK(info.rank < info.world,
                "RANK=" << info.rank << ": not a rank of WORLD_SIZE=" << info.world << " (ranks are 0 to " << info.world - 1 << ")");
    info.source = "RANK/WORLD_SIZE";
  } else if (env.count("SLURM_PROCID") && env.count("SLURM_NTASKS")) {
    info.world = int(EnvironmentNumber(env, "SLURM_NTASKS", 1, 4096));
    info.rank = int(EnvironmentNumber(env, "SLURM_PROCID", 0, 4095));
    MJNAV_CHECK(info.rank < info.world, "SLURM_PROCID=" << info.rank << ": not a task of SLURM_NTASKS=" << info.world);
    info.source = "SLURM_PROCID/SLURM_NTASKS";
    for (const char* list : {"SLURM_STEP_NODELIST", "SLURM_JOB_NODELIST"})
      if (env.count(list)) {
        info.master_addr = FirstSlurmHost(env.at(list));
        break;
      }
    // One port per job step, so steps sharing a node do not meet each other's rank 0.
    if (env.count("SLURM_JOB_ID")) {
      const long long job = EnvironmentNumber(env, "SLURM_JOB_ID", 0, 1LL << 40);
      const long long step = env.count("SLURM_STEP_ID") ? EnvironmentNumber(env, "SLURM_STEP_ID", 0, 1LL << 33) : 0;
      info.master_port = int(20000 + (job * 16 + step) % 40000);
    }
  }
  if (env.count("MASTER_ADDR")) {
    info.master_addr = env.at("MASTER_ADDR");
    MJNAV_CHECK(!info.master_addr.empty(), "MASTER_ADDR is empty: give rank 0's host name or address");
  }
  if (env.count("MASTER_PORT")) info.master_port = int(EnvironmentNumber(env, "MASTER_PORT", 1, 65535));
  return info;
}

Environment RankSecretEnvironment() {
  return ReadEnvironment({"MJNAV_DIST_SECRET", "MJNAV_DIST_SECRET_FILE", "XDG_CONFIG_HOME", "HOME"});
}

std::function<std::string()> RankSecretSource(const Environment& env, bool leader) {
  namespace fs = std::filesystem;
  if (env.count("MJNAV_DIST_SECRET")) {
    const std::string secret = env.at("MJNAV_DIST_SECRET");
    MJNAV_CHECK(secret.size() >= kMinRankSecretBytes,
                "MJNAV_DIST_SECRET: " << secret.size() << " characters; the ranks' secret needs at least " << kMinRankSecretBytes);
    return [secret] { return secret; };
  }
  const bool given = env.count("MJNAV_DIST_SECRET_FILE") > 0;
  fs::path file;
  if (given) {
    file = env.at("MJNAV_DIST_SECRET_FILE");
    std::error_code ec;
    MJNAV_CHECK(fs::is_regular_file(file, ec), "MJNAV_DIST_SECRET_FILE " << file.string() << ": no such file");
  } else {
    const fs::path config = env.count("XDG_CONFIG_HOME") && !env.at("XDG_CONFIG_HOME").empty()
                                ? fs::path(env.at("XDG_CONFIG_HOME"))
                                : env.count("HOME") ? fs::path(env.at("HOME")) / ".config" : fs::temp_directory_path();
    file = config / "mjnav" / "ranks.secret";
    std::error_code ec;
    if (leader && !fs::exists(file, ec)) {
      fs::create_directories(file.parent_path(), ec);
      MJNAV_CHECK(!ec, file.parent_path().string() << ": cannot create directory for the ranks' secret: " << ec.message());
      std::random_device device;  // the operating system's entropy, not the run's seed
      std::string secret;
      for (int k = 0; k < 32; ++k) {
        char hex[3];
        std::snprintf(hex, sizeof hex, "%02x", unsigned(device() & 0xff));
        secret += hex;
      }
      // Readable by its owner only from its creation; renamed into place whole.
      const fs::path temp = file.string() + ".tmp-" + std::to_string(::getpid());
      ::unlink(temp.c_str());
      const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0600);
      const std::string text = secret + "\n";
      const bool written = fd >= 0 && ::write(fd, text.data(), text.size()) == ssize_t(text.size());
      if (fd >= 0) ::close(fd);
      if (written) fs::rename(temp, file, ec);
      if (!written || ec) ::unlink(temp.c_str());
      MJNAV_CHECK(written && !ec, file.string() << ": cannot write the ranks' secret");
    }
  }
  return [file, given] {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec) || fs::file_size(file, ec) > 1024) return std::string();
    std::string secret = ReadFile(file);
    while (!secret.empty() && (secret.back() == '\n' || secret.back() == '\r')) secret.pop_back();
    MJNAV_CHECK(!given || secret.size() >= kMinRankSecretBytes,
                "MJNAV_DIST_SECRET_FILE " << file.string() << ": " << secret.size() << " characters; at least "
                                          << kMinRankSecretBytes << " are needed");
    return secret;
  };
}

std::string JoinRecordText(const JoinRecord& record) {
  return Json({{"world", record.world}, {"software_version", record.software_version},
               {"config", ParseJson(record.config, "the run's configuration")}})
      .dump();
}

JoinRecord ReadJoinRecord(const std::string& raw, const std::string& source) {
  constexpr size_t kMaxJoinRecordBytes = 1 << 20;  // a run's options are a few kB
  MJNAV_CHECK(raw.size() <= kMaxJoinRecordBytes,
              source << ": " << raw.size() << " bytes, more than the " << kMaxJoinRecordBytes << " a record may have");
  const Json j = ParseJson(raw, source);
  const JsonField record(j, source);
  record.AllowOnly({"world", "software_version", "config"});
  JoinRecord r;
  r.world = record["world"].Int(1, 1000000);
  r.software_version = record["software_version"].String();
  if (!record["config"].raw().is_object()) record["config"].Fail("must be an object (the run's options)");
  r.config = record["config"].raw().dump();
  return r;
}

}  // namespace mjnav
