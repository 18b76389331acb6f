#include "text/Numbers.h"

#include <charconv>

namespace imulab::text {

namespace {
// The longest shortest form, "-2.2250738585072014e-308", is 24 characters.
constexpr int kRoom = 32;

int write(char (&buf)[kRoom], double v)
{
    return int(std::to_chars(buf, buf + kRoom, v).ptr - buf);
}
} // namespace

void appendShortest(std::string &out, double v)
{
    char buf[kRoom];
    out.append(buf, std::size_t(write(buf, v)));
}

QString shortest(double v)
{
    char buf[kRoom];
    return QString::fromLatin1(buf, write(buf, v));
}

} // namespace imulab::text
