// Numbers as messages show them, one definition of each style.
#pragma once

#include <charconv>
#include <cstdio>
#include <string>

namespace pourpack::detail {

/// The shortest text that reads back as the same double (std::to_chars): a
/// value shown as the user typed it.
inline std::string shortest_text(double v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

/// %.17g: every bit of a value read from a file.
inline std::string text_17g(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

/// %.10g: a measured quantity in a checker's report (positions, gaps).
inline std::string text_10g(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.10g", v);
    return buf;
}

/// %g: a length in a picture's message or label, short.
inline std::string text_g(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
}

/// One number in a printf format of the caller's ("%.3f", "%g"): a figure's
/// labels and legends.
inline std::string printf_text(const char* format, double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

}  // namespace pourpack::detail
