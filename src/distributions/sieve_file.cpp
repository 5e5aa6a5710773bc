// Reading a sieve analysis (cumulative size curve) from a CSV file.
//
// Format: one point per line, "radius,cumulative" (',' ';' or tab between the
// two columns); blank lines and lines starting with '#' are skipped; the first
// remaining line is a header when its first column is not a number; a UTF-8
// byte order mark and CRLF line ends are accepted. The cumulative column holds
// fractions (all <= 1) or percent (some value > 1).
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <utility>
#include <system_error>
#include <vector>

#include "io/atomic_file.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/error.hpp"
#include "io/number_text.hpp"

namespace pourpack {

namespace {

std::string_view trim_space(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\n\v\f");
    if (first == std::string_view::npos) return {};
    const auto last = s.find_last_not_of(" \t\r\n\v\f");
    return s.substr(first, last - first + 1);
}

// The whole field as a double (a leading '+' allowed), or false.
bool parse_number(std::string_view s, double& out) {
    if (!s.empty() && s.front() == '+') {
        s.remove_prefix(1);
        if (!s.empty() && s.front() == '-') return false;
    }
    if (s.empty()) return false;
    const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
    return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

std::vector<std::string_view> split_sieve_fields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t start = 0;
    while (true) {
        const auto pos = line.find_first_of(",;\t", start);
        fields.push_back(trim_space(line.substr(start, pos == std::string_view::npos ? pos : pos - start)));
        if (pos == std::string_view::npos) break;
        start = pos + 1;
    }
    return fields;
}

}  // namespace

RadiusDistribution RadiusDistribution::from_sieve_file(const std::string& path, FractionBasis basis) {
    const std::string where = "sieve file '" + path + "'";
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) throw InputError("cannot read " + where + ": is a directory");
    std::ifstream in(path);
    if (!in) throw InputError("cannot read " + where + ": " + std::strerror(errno));

    std::vector<double> radii;
    std::vector<double> cumulative;
    std::string line;
    std::size_t line_no = 0;
    bool seen_content = false;
    while (std::getline(in, line)) {
        ++line_no;
        std::string_view text = line;
        if (line_no == 1 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM
        text = trim_space(text);
        if (text.empty() || text.front() == '#') continue;
        const auto at_line = [&](const std::string& msg) {
            return InputError(where + " line " + std::to_string(line_no) + ": " + msg);
        };
        const auto fields = split_sieve_fields(text);
        double r = 0.0;
        if (!seen_content) {
            seen_content = true;
            if (!parse_number(fields.front(), r)) continue;  // header line
        }
        if (fields.size() != 2)
            throw at_line("expected 2 columns (radius,cumulative), got " + std::to_string(fields.size()));
        double c = 0.0;
        if (!parse_number(fields[0], r)) throw at_line("radius is not a number: " + io::detail::quote(fields[0]));
        if (!parse_number(fields[1], c)) throw at_line("cumulative is not a number: " + io::detail::quote(fields[1]));
        if (!std::isfinite(r)) throw at_line("radius must be finite, got " + detail::shortest_text(r));
        if (!(r > 0.0)) throw at_line("radius must be > 0, got " + detail::shortest_text(r));
        if (!std::isfinite(c)) throw at_line("cumulative must be finite, got " + detail::shortest_text(c));
        if (c < 0.0) throw at_line("cumulative must be >= 0, got " + detail::shortest_text(c));
        if (!radii.empty() && !(r > radii.back()))
            throw at_line("radius not increasing (" + detail::shortest_text(r) + " after " + detail::shortest_text(radii.back()) + ")");
        if (!cumulative.empty() && c < cumulative.back())
            throw at_line("cumulative decreasing (" + detail::shortest_text(c) + " after " + detail::shortest_text(cumulative.back()) + ")");
        radii.push_back(r);
        cumulative.push_back(c);
    }
    if (in.bad()) throw InputError("cannot read " + where + ": read error");

    // Percent or fractions: the curve is normalised anyway, but a percent
    // curve must not pass 100.
    if (!cumulative.empty() && cumulative.back() > 1.0) {
        if (cumulative.back() > 100.0)
            throw InputError(where + ": cumulative percent above 100, got " + detail::shortest_text(cumulative.back()));
        for (double& c : cumulative) c /= 100.0;
    }
    try {
        return tabulated(std::move(radii), std::move(cumulative), basis);
    } catch (const InputError& e) {
        throw InputError(where + ": " + e.what());
    }
}

}  // namespace pourpack
