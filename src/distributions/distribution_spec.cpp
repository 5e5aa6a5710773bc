// The size-distribution options (--radius, --mixture, --by, --normal,
// --lognormal, --sieve) parsed from their text into a RadiusDistribution: the
// one place that reads them, for the command line and for summary.json.
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "io/atomic_file.hpp"
#include "pourpack/distribution.hpp"
#include "pourpack/error.hpp"

namespace pourpack {

namespace {

/// The option's text for a message: in quotes, control characters escaped.
std::string shown(std::string_view text) {
    std::string out = "'";  // (appended, not "'" + ...: g++ 12 warns falsely on that, -Wrestrict)
    out += io::detail::printable(text);
    out += '\'';
    return out;
}


/// "A:B" as two numbers (or "A" as one, when min_n is 1).
std::vector<double> parse_tuple(std::string_view text, std::string_view option, std::size_t min_n,
                                std::size_t max_n) {
    const std::vector<std::string_view> parts = split_list(text, ':');
    if (parts.size() < min_n || parts.size() > max_n)
        throw InputError(std::string(option) + ": " + shown(text) + " has " + std::to_string(parts.size()) +
                         " values, expected " + std::to_string(min_n) +
                         (max_n > min_n ? " to " + std::to_string(max_n) : std::string()));
    std::vector<double> v;
    for (const std::string_view part : parts) v.push_back(parse_option_number(part, option));
    return v;
}

/// Builds with `make`, prefixing a rejection with the options it came from.
template <class Make>
RadiusDistribution named(const std::string& options, Make make) {
    try {
        return make();
    } catch (const InputError& e) {
        throw InputError(options + ": " + e.what());
    }
}

}  // namespace

double parse_option_number(std::string_view text, std::string_view option) {
    double v = 0.0;
    const char* b = text.data();
    const char* e = text.data() + text.size();
    if (b != e && *b == '+') {
        ++b;
        if (b != e && *b == '-') b = e;  // "+-1" is not a number
    }
    const auto [ptr, ec] = std::from_chars(b, e, v);
    if (b == e || ec != std::errc() || ptr != e)
        throw InputError(std::string(option) + ": " + shown(text) + " is not a number");
    if (!std::isfinite(v)) throw InputError(std::string(option) + ": " + shown(text) + " is not a finite number");
    return v;
}

std::vector<std::string_view> split_list(std::string_view s, char sep) {
    std::vector<std::string_view> parts;
    std::size_t start = 0;
    for (;;) {
        const std::size_t k = s.find(sep, start);
        parts.push_back(s.substr(start, k == std::string_view::npos ? std::string_view::npos : k - start));
        if (k == std::string_view::npos) return parts;
        start = k + 1;
    }
}

FractionBasis parse_fraction_basis(std::string_view text) {
    if (text == "number") return FractionBasis::Number;
    if (text == "area") return FractionBasis::Area;
    if (text == "volume") return FractionBasis::Volume;
    throw InputError("--by: " + shown(text) + " is not 'number', 'area' or 'volume'");
}

MixtureSpec parse_mixture_spec(std::string_view text) {
    MixtureSpec m;
    for (const std::string_view entry : split_list(text, ',')) {
        if (entry.find(':') == std::string_view::npos)
            throw InputError("--mixture: entry " + shown(entry) + " of " + shown(text) +
                             " is not RADIUS:FRACTION");
        const std::vector<double> rf = parse_tuple(entry, "--mixture", 2, 2);
        m.radii.push_back(rf[0]);
        m.fractions.push_back(rf[1]);
    }
    return m;
}

RadiusDistribution make_distribution(const DistributionSpec& a) {
    const FractionBasis basis = parse_fraction_basis(a.by);
    const int kinds = !a.mixture.empty() + !a.sieve.empty() + !a.normal.empty() + !a.lognormal.empty();
    if (kinds > 1) throw InputError("give only one of --mixture, --sieve, --normal, --lognormal");
    if (!a.mixture.empty()) {
        if (!a.radius.empty()) throw InputError("give either --radius or --mixture, not both");
        MixtureSpec m = parse_mixture_spec(a.mixture);
        return named("--mixture " + shown(a.mixture), [&] {
            return RadiusDistribution::mixture(std::move(m.radii), std::move(m.fractions), basis);
        });
    }
    if (!a.sieve.empty()) {
        if (!a.radius.empty()) throw InputError("give either --radius or --sieve, not both");
        return RadiusDistribution::from_sieve_file(a.sieve, basis);  // its messages name the file
    }
    if (!a.normal.empty() || !a.lognormal.empty()) {
        const bool normal = !a.normal.empty();
        const std::string opt = normal ? "--normal" : "--lognormal";
        const std::string& text = normal ? a.normal : a.lognormal;
        const std::vector<double> ps = parse_tuple(text, opt, 2, 2);
        std::string options = opt + " " + shown(text);
        double lo, hi;
        if (!a.radius.empty()) {
            const std::vector<double> range = parse_tuple(a.radius, "--radius", 2, 2);
            lo = range[0];
            hi = range[1];
            options += " --radius " + shown(a.radius);
        } else if (normal) {  // default truncation: mean +- 3 sd
            lo = ps[0] - 3.0 * ps[1];
            hi = ps[0] + 3.0 * ps[1];
            if (!(lo > 0.0))
                throw InputError(options + ": mean - 3 sd <= 0, give the range with --radius A:B");
        } else {  // median * exp(+-3 sigma)
            lo = ps[0] * std::exp(-3.0 * ps[1]);
            hi = ps[0] * std::exp(3.0 * ps[1]);
        }
        return named(options, [&] {
            return normal ? RadiusDistribution::normal(ps[0], ps[1], lo, hi)
                          : RadiusDistribution::lognormal(ps[0], ps[1], lo, hi);
        });
    }
    const std::string_view radius = a.radius.empty() ? std::string_view("7") : std::string_view(a.radius);
    const std::vector<double> r = parse_tuple(radius, "--radius", 1, 2);
    return named("--radius " + shown(radius), [&] {
        return r.size() == 1 ? RadiusDistribution::mono(r[0]) : RadiusDistribution::uniform(r[0], r[1]);
    });
}

}  // namespace pourpack
