// summary.json (parse_summary, the box and parameters a folder's readers
// use). An accepted summary must give a box with finite positive sides (an
// open top at most) and a finite area, and eps, neck, zone finite and >= 0.
#include <cmath>
#include <string_view>

#include "fuzz_support.hpp"
#include "pourpack/folder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace pourpack;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    FolderSummary s;
    if (!fuzz::accepts("summary.json", [&] { s = parse_summary(text, "summary.json"); })) return 0;
    FUZZ_CHECK(s.present);
    const Container& b = s.box;
    FUZZ_CHECK(b.dimension == 2 || b.dimension == 3);
    FUZZ_CHECK(std::isfinite(b.width) && b.width > 0.0);
    FUZZ_CHECK(b.height > 0.0 && !std::isnan(b.height));
    if (b.dimension == 3) FUZZ_CHECK(std::isfinite(b.depth) && b.depth > 0.0);
    if (b.has_lid()) FUZZ_CHECK(std::isfinite(b.width * b.height * (b.dimension == 3 ? b.depth : 1.0)));
    FUZZ_CHECK(std::isfinite(s.eps) && s.eps >= 0.0);
    FUZZ_CHECK(std::isfinite(s.neck) && s.neck >= 0.0);
    FUZZ_CHECK(std::isfinite(s.zone) && s.zone >= 0.0);
    FUZZ_CHECK(std::isfinite(s.rmin) && std::isfinite(s.rmax) && s.rmin >= 0.0 && s.rmax >= 0.0);
    if (s.has_n) FUZZ_CHECK(static_cast<double>(s.n) <= 9007199254740992.0);
    FUZZ_CHECK(s.json == text);
    return 0;
}
