// The one folder loader (folder.hpp): every command reads packings through it.

#include "pourpack/folder.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "pourpack/error.hpp"
#include "pourpack/io.hpp"
#include "pourpack/npy.hpp"

namespace fs = std::filesystem;

namespace pourpack {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double v) {
    std::ostringstream s;
    s.precision(17);
    s << v;
    return s.str();
}

/// A number of the summary: present, a number, finite; InputError otherwise.
double number_at(const nlohmann::json& obj, const char* key, const std::string& name) {
    const auto it = obj.find(key);
    if (it == obj.end()) throw InputError(name + ": '" + key + "' is missing");
    if (!it->is_number()) throw InputError(name + ": '" + key + "' is not a number: " + it->dump());
    const double v = it->get<double>();
    if (!std::isfinite(v)) throw InputError(name + ": '" + key + "' is not finite, got " + num(v));
    return v;
}

double optional_number(const nlohmann::json& obj, const char* key, double fallback, const std::string& name) {
    if (!obj.contains(key) || obj.at(key).is_null()) return fallback;
    return number_at(obj, key, name);
}

}  // namespace

void check_box(const Container& box, const std::string& where, bool open_top_allowed) {
    if (box.dimension != 2 && box.dimension != 3)
        throw InputError(where + ": dimension must be 2 or 3, got " + std::to_string(box.dimension));
    auto side = [&](const char* name, double v) {
        if (!std::isfinite(v) || !(v > 0.0))
            throw InputError(where + ": " + name + " must be a finite positive number, got " + num(v));
    };
    side("width", box.width);
    if (box.dimension == 3) side("depth", box.depth);
    if (box.has_lid() || !open_top_allowed || std::isnan(box.height)) side("height", box.height);
    double measure = box.width * (box.dimension == 3 ? box.depth : 1.0);
    if (box.has_lid()) measure *= box.height;
    if (!std::isfinite(measure))
        throw InputError(where + ": the box " + num(box.width) + (box.dimension == 3 ? " x " + num(box.depth) : "") +
                         (box.has_lid() ? " x " + num(box.height) : "") + " is too large (its " +
                         (box.dimension == 3 ? "volume" : "area") + " overflows)");
}

FolderSummary parse_summary(std::string_view text, const std::string& name) {
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::exception& e) {
        throw InputError(name + ": " + e.what());
    }
    if (!doc.is_object()) throw InputError(name + ": not a JSON object");
    const auto par_it = doc.find("parameters");
    if (par_it == doc.end() || !par_it->is_object()) throw InputError(name + ": no \"parameters\" object");
    const nlohmann::json& par = *par_it;
    FolderSummary s;
    s.present = true;
    const double dim = optional_number(doc, "dimension", 2.0, name);
    if (dim != 2.0 && dim != 3.0) throw InputError(name + ": dimension must be 2 or 3, got " + num(dim));
    s.box.dimension = static_cast<int>(dim);
    s.box.width = number_at(par, "width", name);
    if (s.box.dimension == 3) s.box.depth = number_at(par, "depth", name);
    s.box.height = par.contains("height") && par.at("height").is_null() ? kInf : number_at(par, "height", name);
    if (par.contains("periodic")) {
        if (!par.at("periodic").is_boolean())
            throw InputError(name + ": 'periodic' is not true or false: " + par.at("periodic").dump());
        s.box.periodic = par.at("periodic").get<bool>();
    }
    check_box(s.box, name);
    s.eps = optional_number(par, "eps", 0.0, name);
    if (s.eps < 0.0) throw InputError(name + ": eps must be >= 0, got " + num(s.eps));
    s.neck = optional_number(par, "neck", 0.0, name);
    if (s.neck < 0.0) throw InputError(name + ": neck must be >= 0, got " + num(s.neck));
    s.zone = optional_number(par, "zone", 4.0, name);
    if (s.zone < 0.0 || s.zone > 1e6) throw InputError(name + ": zone must be in [0, 1e6], got " + num(s.zone));
    // Radii and the particle count, when the summary gives them: the loader
    // checks them against the particles (load_folder).
    s.rmin = optional_number(par, "rmin", 0.0, name);
    s.rmax = optional_number(par, "rmax", 0.0, name);
    if (par.contains("rmin") && !(s.rmin > 0.0)) throw InputError(name + ": rmin must be > 0, got " + num(s.rmin));
    if (par.contains("rmax") && !(s.rmax >= s.rmin && s.rmax > 0.0))
        throw InputError(name + ": rmax must be > 0 and >= rmin, got " + num(s.rmax));
    if (doc.contains("n")) {
        const double n = number_at(doc, "n", name);
        if (!(n >= 0.0 && n <= 9.007199254740992e15 && n == std::floor(n)))
            throw InputError(name + ": n must be a particle count, got " + doc.at("n").dump());
        s.n = static_cast<std::uint64_t>(n);
        s.has_n = true;
    }
    s.json = std::string(text);
    return s;
}

LoadedFolder load_folder(const std::string& dir_name, const FolderLoadOptions& options) {
    const fs::path dir(dir_name);
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) throw InputError("'" + dir_name + "' is not a folder");
    LoadedFolder out;
    const fs::path summary = dir / "summary.json";
    if (fs::exists(summary, ec)) {
        out.summary = parse_summary(io::read_text_file(summary.string()), summary.string());
        out.packing.box = out.summary.box;
    } else if (!options.width) {
        throw InputError("'" + dir_name +
                         "' has no summary.json: an incomplete run (generate writes it last), or a packing from "
                         "elsewhere (then give the box with --width and --height)");
    } else {
        out.packing.box.height = kInf;  // no lid unless given
        if (options.depth) out.packing.box.dimension = 3;
    }
    if (options.width) out.packing.box.width = *options.width;
    if (options.height) out.packing.box.height = *options.height;
    if (options.depth) out.packing.box.depth = *options.depth;
    check_box(out.packing.box, "'" + dir_name + "'");
    const int dimension = out.packing.box.dimension;  // the readers set the particles' own

    const fs::path csv = dir / "particles.csv", npy = dir / "particles.npy";
    if (fs::exists(csv, ec)) {
        io::read_particles_csv(csv.string(), out.packing);
        out.particles_file = csv.string();
    } else if (fs::exists(npy, ec)) {
        io::read_particles_npy(npy.string(), out.packing);
        out.particles_file = npy.string();
    } else {
        throw InputError("'" + dir_name + "' has neither particles.csv nor particles.npy");
    }
    if (out.packing.box.dimension != dimension) {
        if (out.summary.present || options.depth || out.packing.box.dimension == 2)
            throw InputError(out.particles_file + " holds " + (out.packing.box.dimension == 3 ? "spheres (3D)" : "discs (2D)") +
                             " but " + (out.summary.present ? "summary.json says" : "the options say") + " dimension " +
                             std::to_string(dimension));
        throw InputError(out.particles_file + " holds spheres (3D): give the box's depth with --depth");
    }
    const Packing& p = out.packing;
    const Container& box = p.box;
    if (out.summary.has_n && out.summary.n != p.size())
        throw InputError(out.particles_file + " holds " + std::to_string(p.size()) + " particles, summary.json says n = " +
                         std::to_string(out.summary.n));
    if (out.summary.rmax > 0.0 && p.size() &&
        (p.max_radius() > out.summary.rmax * (1 + 1e-12) || p.min_radius() < out.summary.rmin * (1 - 1e-12)))
        throw InputError(out.particles_file + ": radii " + num(p.min_radius()) + ".." + num(p.max_radius()) +
                         " outside summary.json's rmin..rmax " + num(out.summary.rmin) + ".." + num(out.summary.rmax));
    const int up = box.dimension - 1;
    for (std::size_t i = 0; i < p.size(); ++i) {
        // The readers refuse non-finite values and radii <= 0; a particle
        // that does not even reach into the box means the box is wrong.
        double c[3];
        p.centre(i, c);
        const double r = p.r[i];
        std::string at = "(";
        at += num(c[0]);
        for (int a = 1; a <= up; ++a) at += ", " + num(c[a]);
        at += ")";
        for (int a = 0; a <= up; ++a)
            if (!std::isfinite(c[a] + r) || !std::isfinite(c[a] - r))
                throw InputError(out.particles_file + ": particle " + std::to_string(i + 1) + " at " + at +
                                 " of radius " + num(r) + " reaches beyond the largest number");
        bool outside = false;
        for (int a = 0; a <= up; ++a)
            outside = outside || c[a] + r < 0.0 || ((a < up || box.has_lid()) && c[a] - r > box.extent(a));
        if (outside)
            throw InputError(out.particles_file + ": particle " + std::to_string(i + 1) + " at " + at + " of radius " +
                             num(r) + " lies wholly outside the box " + num(box.width) +
                             (box.dimension == 3 ? " x " + num(box.depth) : std::string()) + " x " +
                             (box.has_lid() ? num(box.height) : std::string("open top")));
    }

    out.eps = options.eps ? *options.eps
              : out.summary.present ? out.summary.eps
                                    : 1e-6 * p.min_radius();
    out.neck = options.neck ? *options.neck : out.summary.neck;
    if (!std::isfinite(out.eps) || out.eps < 0.0) throw InputError("eps must be a finite number >= 0, got " + num(out.eps));
    if (!std::isfinite(out.neck) || out.neck < 0.0 || (p.size() && out.neck >= p.min_radius()))
        throw InputError("neck must be >= 0 and below the smallest radius " + num(p.min_radius()) + ", got " +
                         num(out.neck));

    const fs::path mtx = dir / "contacts.mtx", cnpy = dir / "contacts.npy";
    if (!options.contacts_from_geometry && fs::exists(mtx, ec)) {
        out.graph = io::read_contacts_mtx(mtx.string(), box.dimension);
        out.contacts_file = mtx.string();
    } else if (!options.contacts_from_geometry && fs::exists(cnpy, ec)) {
        out.graph = io::read_contacts_npy(cnpy.string(), p.size(), box.dimension);
        out.contacts_file = cnpy.string();
    }
    if (!out.contacts_file.empty()) {
        out.contacts_from_file = true;
        if (out.graph.discs() != p.size())
            throw InputError(out.contacts_file + " has " + std::to_string(out.graph.discs()) +
                             " particle nodes, " + out.particles_file + " " + std::to_string(p.size()) + " particles");
        if (out.graph.dimension() != box.dimension)
            throw InputError(out.contacts_file + " is a " + std::to_string(out.graph.dimension()) +
                             "D matrix, the packing is " + std::to_string(box.dimension) + "D");
    } else {
        out.graph = ContactGraph::build(p, out.eps, out.neck);
    }
    return out;
}

}  // namespace pourpack
