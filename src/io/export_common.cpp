// The exchange formats' shared helpers, the metadata taken from a folder's
// summary.json, and the writer for a format chosen by name.

#include "io/export_common.hpp"

#include <nlohmann/json.hpp>
#include <string>

#include "pourpack/error.hpp"
#include "pourpack/export.hpp"

namespace pourpack::io {

namespace detail {

void check_export(const std::string& path, const Packing& packing, const ContactGraph& graph, const Container& box) {
    if (box.dimension != 2 && box.dimension != 3)
        throw InputError("cannot write '" + path + "': dimension " + std::to_string(box.dimension) + " (expected 2 or 3)");
    const std::size_t n = packing.size();
    if (packing.x.size() != n || packing.y.size() != n || (box.dimension == 3 && packing.z.size() != n))
        throw InputError("cannot write '" + path + "': the packing's coordinates are not " +
                         std::to_string(box.dimension) + "D for " + std::to_string(n) + " particles");
    if (graph.discs() != packing.size() || graph.dimension() != box.dimension)
        throw InputError("cannot write '" + path + "': the contact graph (" + std::to_string(graph.discs()) +
                         " particles, dimension " + std::to_string(graph.dimension()) + ") is not the packing's (" +
                         std::to_string(packing.size()) + " particles, dimension " + std::to_string(box.dimension) +
                         ")");
}

double closed_height(const Packing& packing, const Container& box) noexcept {
    if (box.has_lid()) return box.height;
    const double top = packing.top();
    return top > 0.0 ? top : 1.0;
}

double slab_half_thickness(const Packing& packing) noexcept {
    const double rmax = packing.max_radius();
    return rmax > 0.0 ? rmax : 0.5;
}

std::string shortest(double v) {
    char buffer[32];
    const auto res = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, res.ptr);
}

}  // namespace detail

ExportMetadata export_metadata(const LoadedFolder& folder) {
    ExportMetadata m = export_metadata(folder.summary);
    m.eps = folder.eps;
    m.neck = folder.neck;
    return m;
}

ExportMetadata export_metadata(const FolderSummary& summary) {
    ExportMetadata m;
    m.eps = summary.eps;
    m.neck = summary.neck;
    if (summary.rmin > 0.0) m.rmin = summary.rmin;
    if (summary.rmax > 0.0) m.rmax = summary.rmax;
    if (!summary.present || summary.json.empty()) return m;
    // The summary was checked when parsed; what is read here is optional.
    const auto doc = nlohmann::json::parse(summary.json, nullptr, false);
    if (!doc.is_object() || !doc.contains("parameters") || !doc["parameters"].is_object()) return m;
    const auto& par = doc["parameters"];
    if (par.contains("seed") && par["seed"].is_number_unsigned()) m.seed = par["seed"].get<std::uint64_t>();
    if (par.contains("distribution_description") && par["distribution_description"].is_string())
        m.distribution = par["distribution_description"].get<std::string>();
    return m;
}

ExportFormat parse_export_format(std::string_view name) {
    if (name == "mat") return ExportFormat::Mat;
    if (name == "xyz") return ExportFormat::Xyz;
    if (name == "lammps") return ExportFormat::Lammps;
    if (name == "vtp") return ExportFormat::Vtp;
    throw InputError("unknown export format '" + std::string(name) + "' (expected mat, xyz, lammps or vtp)");
}

const char* export_format_name(ExportFormat format) noexcept {
    switch (format) {
        case ExportFormat::Mat: return "mat";
        case ExportFormat::Xyz: return "xyz";
        case ExportFormat::Lammps: return "lammps";
        case ExportFormat::Vtp: return "vtp";
    }
    return "?";
}

const char* export_file_name(ExportFormat format) noexcept {
    switch (format) {
        case ExportFormat::Mat: return "packing.mat";
        case ExportFormat::Xyz: return "packing.xyz";
        case ExportFormat::Lammps: return "packing.data";
        case ExportFormat::Vtp: return "packing.vtp";
    }
    return "packing";
}

void write_export(ExportFormat format, const std::string& path, const Packing& packing, const ContactGraph& graph,
                  const Container& box, const ExportMetadata& metadata) {
    switch (format) {
        case ExportFormat::Mat: write_mat(path, packing, graph, box, metadata); return;
        case ExportFormat::Xyz: write_xyz(path, packing, graph, box, metadata); return;
        case ExportFormat::Lammps: write_lammps_data(path, packing, graph, box, metadata); return;
        case ExportFormat::Vtp: write_vtp(path, packing, graph, box, metadata); return;
    }
}

}  // namespace pourpack::io
