#pragma once

#include <cstddef>

namespace imulab::io::protocol {

/// What the bytes at a position say about a frame starting there.
enum class Verdict { Verifies, DoesNot, NeedMore };

/// Whether a frame that `verifies` (a checksum that can be checked) starts inside the `len` bytes of
/// a claimed frame at b, at a byte `isSync` accepts; n bytes are there. A claimed frame whose own
/// checksum cannot vouch for it is skipped only when this says DoesNot, so it never swallows one
/// that verifies (the MAVLink and Xsens resync rule, docs/acquisition.md).
template<typename IsSync, typename Verify>
Verdict hidesFrame(const unsigned char *b, std::size_t len, std::size_t n, IsSync isSync, Verify verifies)
{
    Verdict v = Verdict::DoesNot;
    for (std::size_t j = 1; j < len; ++j) {
        if (!isSync(b[j]))
            continue;
        const Verdict here = verifies(b + j, n - j);
        if (here == Verdict::Verifies)
            return here;
        if (here == Verdict::NeedMore)
            v = here;
    }
    return v;
}

} // namespace imulab::io::protocol
