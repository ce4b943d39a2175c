// The ranks' store: the secret first, bounded records, deadlines on every wait, and a server
// that a silent, half-sending or greedy peer cannot hold or bloat.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <thread>

#include "core/error.h"
#include "core/rank_store.h"

using namespace mjnav;
using namespace std::chrono_literals;

namespace {

const std::string kSecret = "0123456789abcdef0123";

std::function<std::string()> Secret(const std::string& s) {
  return [s] { return s; };
}

/// A raw TCP connection to the server, for peers that do not follow the protocol.
int RawConnect(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(uint16_t(port));
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0);
  return fd;
}

/// Whether the server closed `fd` within `wait` (reads until end of stream).
bool ClosedWithin(int fd, std::chrono::milliseconds wait) {
  timeval tv{long(wait.count() / 1000), long(wait.count() % 1000) * 1000};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  char buffer[4096];
  while (true) {
    const ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n == 0) return true;
    if (n < 0) return false;
  }
}

}  // namespace

TEST_CASE("rank store: a loopback server serves the requests of clients that know the secret") {
  RankStoreServer server("127.0.0.1", 0, kSecret);
  CHECK(server.bound_address() == "127.0.0.1");
  RankStoreClient a("127.0.0.1", server.port(), Secret(kSecret), 5s);
  RankStoreClient b("localhost", server.port(), Secret(kSecret), 5s);
  a.Set("x", {1, 2, 3});
  CHECK(b.Get("x") == std::vector<uint8_t>{1, 2, 3});
  CHECK(a.Add("n", 5) == 5);
  CHECK(b.Add("n", -2) == 3);
  CHECK(b.Check({"x", "n"}));
  CHECK_FALSE(b.Check({"x", "y"}));
  CHECK(a.NumKeys() == 2);
  // get and wait wait for the key another rank sets later
  std::thread later([&] {
    std::this_thread::sleep_for(200ms);
    RankStoreClient c("127.0.0.1", server.port(), Secret(kSecret), 5s);
    c.Set("late", {7});
  });
  CHECK(b.Get("late") == std::vector<uint8_t>{7});
  a.Wait({"late", "x"}, 1s);
  later.join();
  CHECK(a.Delete("x"));
  CHECK_FALSE(a.Delete("x"));
  // a key never set: the wait ends at its deadline, naming the store
  CHECK_THROWS_WITH(a.Wait({"never"}, 300ms), Catch::Contains("no answer in time"));
}

TEST_CASE("rank store: a wrong secret, a silent peer, half a record and a huge announced size are refused") {
  RankStoreLimits limits;
  limits.hello_timeout = 300ms;
  limits.max_value_bytes = 1 << 20;
  RankStoreServer server("127.0.0.1", 0, kSecret, limits);
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(RankStoreClient("127.0.0.1", server.port(), Secret("another secret, long enough"), 1s, limits),
                    Catch::Contains("refused this rank's secret"));
  CHECK(std::chrono::steady_clock::now() - t0 < 3s);
  // Silent, and half a record: closed after the hello timeout, while others are served.
  const int silent = RawConnect(server.port());
  const int half = RawConnect(server.port());
  REQUIRE(::send(half, "\0\0\0\x20\x01", 5, 0) == 5);
  RankStoreClient ok("127.0.0.1", server.port(), Secret(kSecret), 5s, limits);
  ok.Set("k", {1});
  CHECK(ok.Get("k") == std::vector<uint8_t>{1});
  CHECK(ClosedWithin(silent, 3000ms));
  CHECK(ClosedWithin(half, 3000ms));
  ::close(silent);
  ::close(half);
  // 4.5 GB announced before the secret: refused at once, nothing allocated for it.
  const int greedy = RawConnect(server.port());
  REQUIRE(::send(greedy, "\xff\xff\xff\xf0\x01", 5, 0) == 5);
  CHECK(ClosedWithin(greedy, 3000ms));
  ::close(greedy);
  // After the secret: a value over the limit is refused by the client, a record over it by the server.
  CHECK_THROWS_WITH(ok.Set("big", std::vector<uint8_t>((1 << 20) + 1)), Catch::Contains("a value of"));
  CHECK(ok.NumKeys() == 1);
}

TEST_CASE("rank store: no server, or a secret that is too short, fails within the timeout") {
  const auto t0 = std::chrono::steady_clock::now();
  CHECK_THROWS_WITH(RankStoreClient("127.0.0.1", 1, Secret(kSecret), 500ms), Catch::Contains("is rank 0 started there?"));
  CHECK(std::chrono::steady_clock::now() - t0 < 3s);
  CHECK_THROWS_WITH(RankStoreServer("127.0.0.1", 0, "short"), Catch::Contains("needs 16"));
  CHECK_THROWS_WITH(RankStoreServer("no-such-host.invalid", 0, kSecret), Catch::Contains("cannot be resolved"));
}
