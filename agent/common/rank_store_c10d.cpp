#include "agent/common/rank_store_c10d.h"

namespace mjnav::agent {

RankStoreC10d::RankStoreC10d(std::unique_ptr<RankStoreServer> server, std::unique_ptr<RankStoreClient> client)
    : c10d::Store(client->timeout()), server_(std::move(server)), client_(std::move(client)) {}

void RankStoreC10d::set(const std::string& key, const std::vector<uint8_t>& value) { client_->Set(key, value); }
std::vector<uint8_t> RankStoreC10d::get(const std::string& key) { return client_->Get(key); }
int64_t RankStoreC10d::add(const std::string& key, int64_t value) { return client_->Add(key, value); }
bool RankStoreC10d::deleteKey(const std::string& key) { return client_->Delete(key); }
bool RankStoreC10d::check(const std::vector<std::string>& keys) { return client_->Check(keys); }
int64_t RankStoreC10d::getNumKeys() { return client_->NumKeys(); }
void RankStoreC10d::wait(const std::vector<std::string>& keys) { client_->Wait(keys, timeout_); }
void RankStoreC10d::wait(const std::vector<std::string>& keys, const std::chrono::milliseconds& timeout) {
  client_->Wait(keys, timeout == kNoTimeout ? timeout_ : timeout);
}
void RankStoreC10d::setTimeout(const std::chrono::milliseconds& timeout) {
  c10d::Store::setTimeout(timeout);
  client_->set_timeout(timeout);
}

}  // namespace mjnav::agent
