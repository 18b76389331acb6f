#include "platform/Sha256.h"

#include <openssl/evp.h>

#include <memory>

namespace imulab::platform {

namespace {

/// One context per thread, the algorithm fetched once: OpenSSL 3 looks it up by name otherwise,
/// which for a 6 KB chunk costs as much as hashing it.
struct Hasher
{
    EVP_MD *md = EVP_MD_fetch(nullptr, "SHA256", nullptr);
    EVP_MD_CTX *ctx = EVP_MD_CTX_new();
    ~Hasher()
    {
        EVP_MD_CTX_free(ctx);
        EVP_MD_free(md);
    }
};

} // namespace

QByteArray sha256(const char *data, std::size_t size)
{
    thread_local Hasher h;
    QByteArray digest(32, Qt::Uninitialized);
    unsigned int length = 0;
    if (!h.md || !h.ctx || EVP_DigestInit_ex(h.ctx, h.md, nullptr) != 1 || EVP_DigestUpdate(h.ctx, data, size) != 1 ||
        EVP_DigestFinal_ex(h.ctx, reinterpret_cast<unsigned char *>(digest.data()), &length) != 1 || length != 32)
        return {}; // never equal to a stored digest: a read then fails loudly rather than passing unchecked
    return digest;
}

} // namespace imulab::platform
