// The compiled part of the Python module `pourpack` (python/pourpack/__init__.py
// is the user-facing part): the library's classes and functions as they are,
// results as plain Python objects and numpy arrays. Every long computation
// runs with the GIL released; pourpack::InputError becomes ValueError with
// the library's message (the command line's, since both share the checks).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "pourpack/analysis.hpp"
#include "pourpack/contacts.hpp"
#include "pourpack/deposition.hpp"
#include "pourpack/ensemble.hpp"
#include "pourpack/error.hpp"
#include "pourpack/folder.hpp"
#include "pourpack/generate_options.hpp"
#include "pourpack/output_folder.hpp"
#include "pourpack/packing_writer.hpp"
#include "pourpack/percolation.hpp"
#include "pourpack/validate.hpp"
#include "pourpack/version.hpp"

namespace py = pybind11;
using namespace pourpack;

namespace {

/// A packing with its contact graph and its summary: generated (the
/// deposition is kept, and the arrays are views on its storage) or loaded.
struct PyPacking {
    std::shared_ptr<const Deposition> deposition;  // generated
    Packing loaded;                                // loaded
    ContactGraph graph;
    std::string summary;  // summary.json's object (text)
    double eps = 0.0, neck = 0.0;

    const Packing& packing() const noexcept { return deposition ? deposition->packing() : loaded; }
};

/// A number as a message shows it (-1, 0.25, 1e+07).
std::string shown(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// A read-only numpy view of `data` (n rows, `cols` columns if > 0) whose
/// base is `owner`, so the storage lives as long as the array.
template <class T>
py::array view(const T* data, std::size_t n, std::size_t cols, py::handle owner) {
    static const T empty{};
    const T* ptr = data ? data : &empty;
    py::array a = cols == 0 ? py::array_t<T>({n}, {sizeof(T)}, ptr, owner)
                            : py::array_t<T>({n, cols}, {cols * sizeof(T), sizeof(T)}, ptr, owner);
    py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return a;
}

py::object coordinate(py::object self, int axis) {
    const Packing& p = self.cast<const PyPacking&>().packing();
    if (axis == 2 && p.dimension() != 3) return py::none();
    const std::vector<double>& v = axis == 3 ? p.r : p.coord(axis);
    return view(v.data(), v.size(), 0, self);
}

/// Disc-disc contacts come first in the graph (sorted by row, walls are the
/// highest rows): the first k edges.
std::size_t disc_contacts(const ContactGraph& g) {
    std::size_t k = 0;
    while (k < g.edges().size() && g.edges()[k].row < g.discs()) ++k;
    return k;
}

PyPacking generate(const GenerateOptions& args) {
    DepositionOptions options = make_deposition_options(args);
    const double eps = contact_eps(args, options.radii);
    const double zone = boundary_zone(args);
    PyPacking out;
    {
        py::gil_scoped_release release;
        const auto t0 = std::chrono::steady_clock::now();
        auto deposition = std::make_shared<Deposition>(options);
        deposition->compute();
        const double deposition_s = seconds_since(t0);
        const auto t1 = std::chrono::steady_clock::now();
        out.graph = ContactGraph::build(deposition->packing(), eps, options.neck);
        const double contacts_s = seconds_since(t1);
        const bool dense = packing_files(args, out.graph).dense;
        nlohmann::json s = nlohmann::json::parse(packing_summary(
            deposition->packing(), out.graph, packing_run(*deposition, args.radii, eps, zone), dense));
        s["timings"] = {{"deposition_s", deposition_s}, {"contacts_s", contacts_s}};
        out.summary = s.dump();
        out.deposition = std::move(deposition);
    }
    out.eps = eps;
    out.neck = options.neck;
    return out;
}

PyPacking load(const std::string& dir, std::optional<double> width, std::optional<double> height,
               std::optional<double> eps) {
    FolderLoadOptions options;
    options.width = width;
    options.height = height;
    options.eps = eps;
    PyPacking out;
    {
        py::gil_scoped_release release;
        LoadedFolder f = load_folder(dir, options);
        out.loaded = std::move(f.packing);
        out.graph = std::move(f.graph);
        out.summary = f.summary.present ? f.summary.json : "{}";
        out.eps = f.eps;
        out.neck = f.neck;
    }
    return out;
}

/// Writes the folder as `pourpack generate` does; dense: -1 by size, 0 never,
/// 1 always. Returns the summary written, which becomes the packing's.
std::string save(PyPacking& p, const std::string& dir, const std::string& format, int dense) {
    PackingFiles files;
    files.formats = format_list(format);
    files.dense = dense < 0 ? dense_by_default(p.graph) : dense > 0;
    if (p.deposition && !p.deposition->options().trace.empty()) files.traces = &p.deposition->traces();
    nlohmann::json s = nlohmann::json::parse(p.summary);
    if (s.contains("parameters") && s["parameters"].is_object()) s["parameters"]["dense"] = files.dense;
    std::string written;
    {
        py::gil_scoped_release release;
        OutputFolder folder(dir, "save");
        written = write_packing_folder(folder, p.packing(), p.graph, s.dump(), files);
        folder.keep();
    }
    p.summary = written;
    return written;
}

py::dict histogram(const std::map<std::uint32_t, std::size_t>& h) {
    py::dict d;
    for (const auto& [f, c] : h) d[py::str(std::to_string(f))] = c;
    return d;
}

py::dict coordination(const CoordinationSummary& s) {
    py::dict d;
    d["count"] = s.count;
    d["mean"] = s.mean;
    d["std"] = s.std;
    d["min"] = s.min;
    d["max"] = s.max;
    d["histogram"] = histogram(s.histogram);
    return d;
}

template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
    return py::array_t<T>(static_cast<py::ssize_t>(v.size()), v.data());
}

/// analysis.json's keys (apps/pourpack/analysis_json.cpp), from the result.
py::dict analysis_dict(const AnalysisResult& a) {
    py::dict j;
    j["n"] = a.n;
    j["dimension"] = a.dimension;
    j["width"] = a.width;
    if (a.dimension == 3) j["depth"] = a.depth;
    j["height"] = a.height;
    if (a.periodic) j["periodic"] = true;
    j["rmin"] = a.rmin;
    j["rmax"] = a.rmax;
    j["polydisperse"] = a.polydisperse;
    j["packing_fraction"] = a.packing_fraction;
    j["packing_fraction_union"] = a.packing_fraction_union;
    j["packing_fraction_interior"] = a.packing_fraction_interior;
    j["zone"] = a.zone;
    py::dict w;
    const char* names[] = {"x0", "x1", "y0", "y1", "z0", "z1"};
    for (int k = 0; k < 2 * a.dimension; ++k) w[names[k]] = a.window[static_cast<std::size_t>(k)];
    j["window"] = w;
    j["interior_n"] = a.interior_n;
    j["coordination"] = coordination(a.coordination);
    j["coordination_all"] = coordination(a.coordination_all);
    py::dict walls;
    for (const Wall wall : walls_of(a.dimension)) walls[wall_name(wall)] = a.wall_contacts[static_cast<std::size_t>(wall)];
    j["wall_contacts"] = walls;
    py::list by;
    for (const RadiusClass& c : a.by_radius) {
        py::dict d;
        d["r_lo"] = c.r_lo;
        d["r_hi"] = c.r_hi;
        d["count"] = c.count;
        d["mean_coordination"] = c.mean_coordination;
        by.append(d);
    }
    j["by_radius"] = by;
    std::vector<double> lo, hi, eta, f;
    std::vector<std::size_t> count;
    for (const ProfileBin& b : a.profiles) {
        lo.push_back(b.d_lo);
        hi.push_back(b.d_hi);
        eta.push_back(b.packing_fraction);
        count.push_back(b.count);
        f.push_back(b.mean_coordination);
    }
    py::dict p;
    p["bin_width"] = a.profiles.empty() ? 0.0 : a.profiles[0].d_hi - a.profiles[0].d_lo;
    p["d_lo"] = array_of(lo);
    p["d_hi"] = array_of(hi);
    p["packing_fraction"] = array_of(eta);
    p["count"] = array_of(count);
    p["mean_coordination"] = array_of(f);
    j["profiles"] = p;
    return j;
}

py::dict analyze(const PyPacking& p, std::optional<double> zone, double profile_bin) {
    AnalysisOptions options;
    if (zone && !(*zone >= 0 && *zone <= 1e6))
        throw InputError("--zone must be in [0, 1e6], got " + shown(*zone));
    if (!(profile_bin > 0)) throw InputError("--profile-bin must be > 0, got " + shown(profile_bin));
    if (p.packing().size() == 0) throw InputError("the packing holds no discs");
    options.profile_bin = profile_bin;
    // As `pourpack analyze`: the run's zone, else 4.
    const nlohmann::json s = nlohmann::json::parse(p.summary);
    options.zone = zone ? *zone : s.contains("parameters") ? s["parameters"].value("zone", 4.0) : 4.0;
    PackingAnalysis analysis(options);
    {
        py::gil_scoped_release release;
        analysis.compute(p.packing(), p.graph);
    }
    return analysis_dict(analysis.result());
}

py::dict validate_packing(const PyPacking& p) {
    ValidationOptions options;
    options.eps = p.eps;
    options.neck = p.neck;
    // As `pourpack validate`: the radii against the summary's distribution,
    // exactly when the seed and the attempts are known.
    std::optional<RadiusDistribution> radii;
    const nlohmann::json s = nlohmann::json::parse(p.summary);
    if (s.contains("parameters") && s["parameters"].contains("distribution")) {
        const nlohmann::json& d = s["parameters"]["distribution"];
        DistributionSpec spec;
        for (auto [key, field] : {std::pair{"radius", &spec.radius}, std::pair{"mixture", &spec.mixture},
                                  std::pair{"by", &spec.by}, std::pair{"normal", &spec.normal},
                                  std::pair{"lognormal", &spec.lognormal}, std::pair{"sieve", &spec.sieve}})
            if (d.contains(key) && d[key].is_string()) *field = d[key].get<std::string>();
        radii = make_distribution(spec);
        options.radii = &*radii;
        const nlohmann::json& par = s["parameters"];
        if (par.contains("seed") && par["seed"].is_number_unsigned() && s.contains("attempts") &&
            s["attempts"].is_number_unsigned()) {
            options.draws_known = true;
            options.seed = par["seed"].get<std::uint64_t>();
            options.attempts = s["attempts"].get<std::uint64_t>();
        }
    }
    ValidationReport report;
    {
        py::gil_scoped_release release;
        report = validate(p.packing(), p.graph, options);
    }
    py::dict checks;
    for (const auto& c : report.checks) {
        py::dict d;
        d["failures"] = c.failures;
        d["examples"] = c.examples;
        checks[py::str(c.name)] = d;
    }
    py::dict out;
    out["ok"] = report.ok();
    out["radii_checked"] = radii.has_value();
    out["checks"] = checks;
    return out;
}

py::dict threshold(const ThresholdEstimate& t) {
    py::dict d;
    d["mean"] = t.mean;
    d["ci95"] = t.ci95;
    d["sd"] = t.sd;
    d["min"] = t.min;
    d["max"] = t.max;
    d["runs"] = t.runs;
    d["defined"] = t.defined;
    return d;
}

py::dict power_law(const PowerLawFit& f) {
    py::dict d;
    d["dimension"] = f.exponent;
    d["error"] = f.error;
    d["runs_mean"] = f.runs_mean;
    d["runs_ci95"] = f.runs_ci95;
    d["runs_fitted"] = f.runs_fitted;
    d["scale"] = array_of(f.scale);
    d["value"] = array_of(f.value);
    return d;
}

/// `pourpack percolate` on a packing (apps/pourpack/cmd_percolate.cpp):
/// directions by name ("vertical", "horizontal", "depth"), checked here.
py::dict percolate(const PyPacking& p, const std::string& mode, std::int64_t runs, std::uint64_t seed,
                   const std::vector<std::string>& directions, double top_zone_rmax,
                   const std::optional<std::string>& conducting, std::optional<double> at, std::int64_t points) {
    PercolationOptions options;
    if (mode == "site") options.mode = PercolationMode::Site;
    else if (mode == "bond") options.mode = PercolationMode::Bond;
    else throw InputError("mode: '" + mode + "' is not 'site' or 'bond'");
    if (runs < 1 || runs > 100000000) throw InputError("--runs: '" + std::to_string(runs) + "' is not in 1..100000000");
    if (points < 2 || points > 10000000)
        throw InputError("--points: '" + std::to_string(points) + "' is not in 2..10000000");
    options.runs = static_cast<std::size_t>(runs);
    options.points = static_cast<std::size_t>(points);
    options.seed = seed;
    const Packing& packing = p.packing();
    const int dim = p.graph.dimension();
    options.directions.clear();
    for (const std::string& name : directions) {
        const std::optional<SpanDirection> d = parse_direction(name, dim);
        if (!d) throw InputError("--direction: '" + name + "' is not a direction of a " + std::to_string(dim) + "D packing");
        for (SpanDirection e : options.directions)
            if (e == *d) throw InputError("--direction: '" + name + "' repeats direction " + direction_name(*d));
        options.directions.push_back(*d);
    }
    if (options.directions.empty()) throw InputError("--direction: no direction given");
    if (!(top_zone_rmax >= 0.0)) throw InputError("--top-zone: '" + shown(top_zone_rmax) + "' is negative");
    if (at) {
        if (!(*at >= 0.0 && *at <= 1.0)) throw InputError("--at: '" + shown(*at) + "' is not in [0, 1]");
        options.cluster_sizes_at = *at;
    }
    std::optional<RadiusCondition> condition;
    if (conducting) condition = RadiusCondition::parse(*conducting);
    const nlohmann::json s = nlohmann::json::parse(p.summary);
    double rmax = s.contains("parameters") ? s["parameters"].value("rmax", 0.0) : 0.0;
    if (!(rmax > 0.0)) rmax = packing.max_radius();

    Percolation perc(options);
    std::optional<Conduction> cond;
    std::size_t zone_discs = 0;
    {
        py::gil_scoped_release release;
        ContactGraph graph = p.graph;
        if (top_zone_rmax > 0.0) {
            const std::vector<bool> top = top_zone(packing, top_zone_rmax, rmax);
            for (bool b : top) zone_discs += b;
            graph = with_lid_contacts(graph, top);
        }
        std::optional<Packing> kept;
        if (condition) {
            std::vector<bool> mask(graph.discs());
            for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = (*condition)(packing.r[i]);
            cond = conduction(graph, mask, NetworkGeometry::of(packing));
            graph = induced_subgraph(graph, mask);
            kept = induced_packing(packing, mask);
        }
        perc.compute(graph, NetworkGeometry::of(kept ? *kept : packing));
    }

    py::dict j;
    j["mode"] = mode_name(options.mode);
    j["runs"] = options.runs;
    j["seed"] = options.seed;
    j["points"] = options.points;
    j["discs"] = p.graph.discs();
    j["dimension"] = dim;
    py::dict network;
    network["discs"] = perc.discs();
    network["elements"] = perc.elements();
    j["network"] = network;
    py::list dirs;
    py::dict thresholds;
    py::dict curve;
    const PercolationCurve& c = perc.curve();
    curve["p"] = array_of(c.p);
    for (SpanDirection d : options.directions) {
        dirs.append(direction_name(d));
        thresholds[direction_name(d)] = threshold(perc.threshold(d));
        curve[py::str(std::string("R_") + direction_name(d))] = array_of(c.spanning[static_cast<std::size_t>(d)]);
    }
    curve["P_inf"] = array_of(c.largest);
    curve["S"] = array_of(c.mean_finite);
    j["directions"] = dirs;
    j["threshold"] = threshold(perc.threshold());
    j["thresholds"] = thresholds;
    j["curve"] = curve;
    if (top_zone_rmax > 0.0) {
        py::dict z;
        z["zone"] = top_zone_rmax;
        z["rmax"] = rmax;
        z["top"] = packing.top();
        z["discs"] = zone_discs;
        j["top_zone"] = z;
    } else {
        j["top_zone"] = py::none();
    }
    if (cond) {
        py::dict d;
        d["condition"] = condition->text();
        d["discs"] = cond->discs;
        d["conducting"] = cond->conducting;
        d["fraction"] = cond->fraction;
        d["clusters"] = cond->clusters;
        d["largest_cluster"] = cond->largest_cluster;
        for (SpanDirection dir : options.directions) {
            const auto k = static_cast<std::size_t>(dir);
            py::dict e;
            e["spans"] = cond->spans[k];
            e["spanning_cluster"] = cond->spanning_cluster[k];
            d[direction_name(dir)] = e;
        }
        j["conducting"] = d;
    } else {
        j["conducting"] = py::none();
    }
    const ClusterSizeDistribution& ns = perc.cluster_sizes();
    if (ns.defined) {
        py::dict d;
        d["p"] = ns.p;
        d["occupied"] = ns.occupied;
        d["mean_largest"] = ns.mean_largest;
        d["mean_clusters"] = ns.mean_clusters;
        d["size"] = array_of(ns.size);
        d["count"] = array_of(ns.count);
        d["n_s"] = array_of(ns.n_s);
        j["cluster_sizes"] = d;
    } else {
        j["cluster_sizes"] = py::none();
    }
    const FractalDimension& fd = perc.fractal();
    if (fd.defined) {
        py::dict d;
        d["p"] = fd.p;
        d["occupied"] = fd.occupied;
        d["spacing"] = fd.spacing;
        d["mean_mass"] = fd.mean_mass;
        d["mass_radius"] = power_law(fd.mass_radius);
        d["mass_radius_centre"] = power_law(fd.mass_radius_centre);
        d["box_counting"] = power_law(fd.box_counting);
        j["fractal"] = d;
    } else {
        j["fractal"] = py::none();
    }
    return j;
}

py::dict estimate(const Estimate& e) {
    py::dict d;
    d["mean"] = e.mean;
    d["std"] = e.std;
    d["ci95"] = e.ci95;
    d["count"] = e.count;
    return d;
}

/// ensemble.json's figures (apps/pourpack/analysis_json.cpp) and the columns
/// of runs.csv as arrays.
py::dict ensemble(const GenerateOptions& args, std::int64_t runs, std::int64_t threads) {
    EnsembleOptions options = make_ensemble_options(args, runs, threads);
    Ensemble e(options);
    {
        py::gil_scoped_release release;
        e.compute();
    }
    py::dict j;
    j["runs"] = e.runs().size();
    py::dict metrics;
    for (const auto& [name, est] : e.metrics()) metrics[py::str(name)] = estimate(est);
    j["metrics"] = metrics;
    j["coordination_histogram"] = histogram(e.coordination_histogram());
    std::vector<double> lo, hi;
    std::vector<double> eta_mean, eta_ci, f_mean, f_ci;
    std::vector<std::size_t> eta_runs, f_runs;
    for (const PooledProfileBin& b : e.profiles()) {
        lo.push_back(b.d_lo);
        hi.push_back(b.d_hi);
        eta_mean.push_back(b.packing_fraction.mean);
        eta_ci.push_back(b.packing_fraction.ci95);
        eta_runs.push_back(b.packing_fraction.count);
        f_mean.push_back(b.mean_coordination.mean);
        f_ci.push_back(b.mean_coordination.ci95);
        f_runs.push_back(b.mean_coordination.count);
    }
    py::dict profiles, eta, f;
    profiles["d_lo"] = array_of(lo);
    profiles["d_hi"] = array_of(hi);
    eta["mean"] = array_of(eta_mean);
    eta["ci95"] = array_of(eta_ci);
    eta["runs"] = array_of(eta_runs);
    f["mean"] = array_of(f_mean);
    f["ci95"] = array_of(f_ci);
    f["runs"] = array_of(f_runs);
    profiles["packing_fraction"] = eta;
    profiles["mean_coordination"] = f;
    j["profiles"] = profiles;
    py::dict width;
    width["packing_fraction"] = e.boundary_width_packing_fraction();
    width["coordination"] = e.boundary_width_coordination();
    j["boundary_width_rmax"] = width;
    // runs.csv: run,seed,n,packing_fraction,packing_fraction_interior,f_mean,f_min,f_max,packing_fraction_union
    std::vector<std::uint64_t> run, seed, n, fmin, fmax;
    std::vector<double> pf, pfi, fm, pfu;
    for (const RunRecord& r : e.runs()) {
        run.push_back(r.run + 1);
        seed.push_back(r.seed);
        n.push_back(r.analysis.n);
        pf.push_back(r.analysis.packing_fraction);
        pfi.push_back(r.analysis.packing_fraction_interior);
        fm.push_back(r.analysis.coordination.mean);
        fmin.push_back(r.analysis.coordination.min);
        fmax.push_back(r.analysis.coordination.max);
        pfu.push_back(r.analysis.packing_fraction_union);
    }
    py::dict per_run;
    per_run["run"] = array_of(run);
    per_run["seed"] = array_of(seed);
    per_run["n"] = array_of(n);
    per_run["packing_fraction"] = array_of(pf);
    per_run["packing_fraction_interior"] = array_of(pfi);
    per_run["f_mean"] = array_of(fm);
    per_run["f_min"] = array_of(fmin);
    per_run["f_max"] = array_of(fmax);
    per_run["packing_fraction_union"] = array_of(pfu);
    j["per_run"] = per_run;
    return j;
}

}  // namespace

PYBIND11_MODULE(_pourpack, m) {
    m.doc() = "pourpack: dense random packings of discs and spheres by exact pouring (compiled part)";
    m.attr("__version__") = version;
    py::register_exception_translator([](std::exception_ptr e) {
        try {
            if (e) std::rethrow_exception(e);
        } catch (const InputError& err) {
            PyErr_SetString(PyExc_ValueError, err.what());
        }
    });

    py::class_<DistributionSpec>(m, "DistributionSpec")
        .def(py::init<>())
        .def_readwrite("radius", &DistributionSpec::radius)
        .def_readwrite("mixture", &DistributionSpec::mixture)
        .def_readwrite("by", &DistributionSpec::by)
        .def_readwrite("normal", &DistributionSpec::normal)
        .def_readwrite("lognormal", &DistributionSpec::lognormal)
        .def_readwrite("sieve", &DistributionSpec::sieve);

    py::class_<GenerateOptions>(m, "GenerateOptions", "the generate options as the command line's texts")
        .def(py::init<>())
        .def_readwrite("dim", &GenerateOptions::dim)
        .def_readwrite("width", &GenerateOptions::width)
        .def_readwrite("depth", &GenerateOptions::depth)
        .def_readwrite("height", &GenerateOptions::height)
        .def_readwrite("periodic", &GenerateOptions::periodic)
        .def_readwrite("radii", &GenerateOptions::radii)
        .def_readwrite("seed", &GenerateOptions::seed)
        .def_readwrite("eps", &GenerateOptions::eps)
        .def_readwrite("max_failures", &GenerateOptions::max_failures)
        .def_readwrite("count", &GenerateOptions::count)
        .def_readwrite("method", &GenerateOptions::method)
        .def_readwrite("dy", &GenerateOptions::dy)
        .def_readwrite("neck", &GenerateOptions::neck)
        .def_readwrite("trace", &GenerateOptions::trace)
        .def_readwrite("zone_text", &GenerateOptions::zone_text)
        .def_readwrite("format", &GenerateOptions::format)
        .def_readwrite("dense", &GenerateOptions::dense)
        .def_readwrite("no_dense", &GenerateOptions::no_dense);

    py::class_<PyPacking>(m, "PackingData", "a packing, its contacts and its summary")
        .def_property_readonly("n", [](const PyPacking& p) { return p.packing().size(); })
        .def_property_readonly("dimension", [](const PyPacking& p) { return p.packing().dimension(); })
        .def_property_readonly("x", [](py::object self) { return coordinate(self, 0); })
        .def_property_readonly("y", [](py::object self) { return coordinate(self, 1); })
        .def_property_readonly("z", [](py::object self) { return coordinate(self, 2); })
        .def_property_readonly("r", [](py::object self) { return coordinate(self, 3); })
        .def_property_readonly("box",
                               [](const PyPacking& p) {
                                   const Container& b = p.packing().box;
                                   py::dict d;
                                   d["dimension"] = b.dimension;
                                   d["width"] = b.width;
                                   if (b.dimension == 3) d["depth"] = b.depth;
                                   d["height"] = b.has_lid() ? py::object(py::float_(b.height)) : py::object(py::none());
                                   d["periodic"] = b.periodic;
                                   return d;
                               })
        .def_property_readonly("contacts",
                               [](py::object self) {
                                   const ContactGraph& g = self.cast<const PyPacking&>().graph;
                                   const std::size_t k = disc_contacts(g);
                                   static_assert(sizeof(Edge) == 2 * sizeof(std::uint32_t));
                                   return view(k ? &g.edges()[0].row : nullptr, k, 2, self);
                               })
        .def_property_readonly("wall_contacts",
                               [](const PyPacking& p) {
                                   const ContactGraph& g = p.graph;
                                   const std::size_t k = disc_contacts(g);
                                   py::array_t<std::int64_t> a({g.edges().size() - k, std::size_t{2}});
                                   auto w = a.mutable_unchecked<2>();
                                   for (std::size_t i = k; i < g.edges().size(); ++i) {
                                       w(static_cast<py::ssize_t>(i - k), 0) = g.edges()[i].col;
                                       w(static_cast<py::ssize_t>(i - k), 1) =
                                           g.edges()[i].row - static_cast<std::int64_t>(g.discs());
                                   }
                                   return a;
                               })
        .def_property_readonly("walls",
                               [](const PyPacking& p) {
                                   py::list names;
                                   for (const Wall w : walls_of(p.packing().dimension())) names.append(wall_name(w));
                                   return names;
                               })
        .def_property_readonly("coordination",
                               [](const PyPacking& p) { return array_of(p.graph.coordination()); })
        .def_readonly("eps", &PyPacking::eps)
        .def_readonly("neck", &PyPacking::neck)
        .def_property_readonly("summary_json", [](const PyPacking& p) { return p.summary; })
        .def("save", &save, py::arg("folder"), py::arg("format"), py::arg("dense"));

    m.def("generate", &generate, py::arg("options"));
    m.def("load", &load, py::arg("folder"), py::arg("width") = py::none(), py::arg("height") = py::none(),
          py::arg("eps") = py::none());
    m.def("analyze", &analyze, py::arg("packing"), py::arg("zone") = py::none(), py::arg("profile_bin") = 0.5);
    m.def("validate", &validate_packing, py::arg("packing"));
    m.def("percolate", &percolate, py::arg("packing"), py::arg("mode"), py::arg("runs"), py::arg("seed"),
          py::arg("directions"), py::arg("top_zone"), py::arg("conducting"), py::arg("at"), py::arg("points"));
    m.def("ensemble", &ensemble, py::arg("options"), py::arg("runs"), py::arg("threads"));
    m.def("packing_formats", &packing_formats);
}
