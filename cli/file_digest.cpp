#include "cli/file_digest.h"

#include <openssl/evp.h>

#include <cstdio>
#include <memory>
#include <vector>

#include "core/error.h"

namespace mjnav::cli {

std::string FileSha256(const std::filesystem::path& file) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> in(std::fopen(file.c_str(), "rb"), std::fclose);
  MJNAV_CHECK(in != nullptr, file.string() << ": cannot open to hash it");
  std::unique_ptr<EVP_MD_CTX, void (*)(EVP_MD_CTX*)> ctx(EVP_MD_CTX_new(), EVP_MD_CTX_free);
  MJNAV_CHECK(ctx && EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) == 1, file.string() << ": SHA-256 failed to start");
  std::vector<unsigned char> buffer(1 << 20);
  for (size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), in.get())) > 0;)
    MJNAV_CHECK(EVP_DigestUpdate(ctx.get(), buffer.data(), n) == 1, file.string() << ": SHA-256 failed");
  MJNAV_CHECK(!std::ferror(in.get()), file.string() << ": read failed while hashing it");
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int length = 0;
  MJNAV_CHECK(EVP_DigestFinal_ex(ctx.get(), digest, &length) == 1, file.string() << ": SHA-256 failed");
  static const char* hex = "0123456789abcdef";
  std::string s;
  for (unsigned int i = 0; i < length; ++i) s += {hex[digest[i] >> 4], hex[digest[i] & 15]};
  return s;
}

}  // namespace mjnav::cli
