// sweep.csv read back (sweep.hpp): the table `plot --what sweep` draws. The
// writer is sweep_csv (sweep.cpp); this reader undoes its quoting.
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/error.hpp"
#include "pourpack/sweep.hpp"

namespace pourpack {

namespace {

// The fields of one CSV line, a quoted field's "" read as one quote; false on
// a quote inside an unquoted field, an unterminated quote, or text after a
// closing quote.
bool split_quoted(std::string_view line, std::vector<std::string>& out) {
    out.clear();
    std::size_t i = 0;
    for (;;) {
        std::string field;
        if (i < line.size() && line[i] == '"') {
            for (++i;; ++i) {
                if (i >= line.size()) return false;
                if (line[i] != '"') {
                    field += line[i];
                } else if (i + 1 < line.size() && line[i + 1] == '"') {
                    field += '"';
                    ++i;
                } else {
                    ++i;
                    break;
                }
            }
            if (i < line.size() && line[i] != ',') return false;
        } else {
            const std::size_t end = std::min(line.find(',', i), line.size());
            const std::string_view f = line.substr(i, end - i);
            if (f.find('"') != std::string_view::npos) return false;
            field.assign(f);
            i = end;
        }
        out.push_back(std::move(field));
        if (i >= line.size()) return true;
        ++i;  // the comma
    }
}

}  // namespace

SweepTable read_sweep_csv(const std::string& path) {
    using io::detail::bad_line;
    using io::detail::quote;
    io::detail::LineReader reader(path);
    std::string_view line;
    if (!reader.next(line)) throw InputError(path + ": empty file (sweep.csv starts with its header)");
    std::vector<std::string> fields;
    if (!split_quoted(line, fields)) bad_line(path, 1, "a quote out of place in the header");
    SweepTable t;
    t.metrics = ensemble_metric_names();
    const std::size_t tail = 1 + 2 * t.metrics.size();  // runs, then mean and ci95 of each metric
    if (fields.size() < tail + 1)
        bad_line(path, 1, "the header has " + std::to_string(fields.size()) + " columns: expected the parameters, runs and " +
                              std::to_string(2 * t.metrics.size()) + " metric columns");
    const std::size_t k = fields.size() - tail;
    for (std::size_t j = 0; j < k; ++j) {
        if (fields[j].empty() || fields[j] == "runs") bad_line(path, 1, "parameter column " + quote(fields[j]));
        for (std::size_t i = 0; i < j; ++i)
            if (fields[i] == fields[j]) bad_line(path, 1, "parameter " + quote(fields[j]) + " twice");
        t.parameters.push_back(fields[j]);
    }
    if (fields[k] != "runs") bad_line(path, 1, "column " + std::to_string(k + 1) + " is " + quote(fields[k]) + ", expected 'runs'");
    for (std::size_t m = 0; m < t.metrics.size(); ++m)
        for (const char* suffix : {"_mean", "_ci95"}) {
            const std::size_t c = k + 1 + 2 * m + (suffix[1] == 'c' ? 1 : 0);
            if (fields[c] != t.metrics[m] + suffix)
                bad_line(path, 1, "column " + std::to_string(c + 1) + " is " + quote(fields[c]) + ", expected '" +
                                      t.metrics[m] + suffix + "'");
        }
    t.mean.assign(t.metrics.size(), {});
    t.ci95.assign(t.metrics.size(), {});
    while (reader.next(line)) {
        const std::size_t n = reader.line_number();
        if (!split_quoted(line, fields)) bad_line(path, n, "a quote out of place");
        if (fields.size() != k + tail)
            bad_line(path, n, std::to_string(fields.size()) + " fields, the header has " + std::to_string(k + tail));
        t.values.emplace_back(fields.begin(), fields.begin() + static_cast<std::ptrdiff_t>(k));
        std::uint64_t runs = 0;
        if (!io::detail::parse_uint(fields[k], runs) || runs == 0)
            bad_line(path, n, "runs " + quote(fields[k]) + " is not a whole number >= 1");
        t.runs.push_back(runs);
        for (std::size_t c = k + 1; c < fields.size(); ++c) {
            double v = 0.0;
            if (!io::detail::parse_double(fields[c], v))
                bad_line(path, n, "column " + std::to_string(c + 1) + ": " + quote(fields[c]) + " is not a number");
            const std::size_t m = (c - k - 1) / 2;
            ((c - k - 1) % 2 == 0 ? t.mean : t.ci95)[m].push_back(v);
        }
    }
    if (t.values.empty()) throw InputError(path + ": no point after the header");
    return t;
}

}  // namespace pourpack
