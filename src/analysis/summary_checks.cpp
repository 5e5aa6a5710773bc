// What validation reads from summary.json (validate.hpp): one reading for the
// command line and the Python module.
#include <nlohmann/json.hpp>

#include "pourpack/error.hpp"
#include "pourpack/packing_writer.hpp"
#include "pourpack/validate.hpp"

namespace pourpack {

SummaryChecks summary_checks(std::string_view summary_json) {
    SummaryChecks c;
    if (summary_json.empty()) {
        c.radii_not_checked = "no summary.json: no size distribution";
        return c;
    }
    try {
        const nlohmann::json doc = nlohmann::json::parse(summary_json);
        const nlohmann::json& par = doc.at("parameters");
        // Random sequential addition: no gravity, nothing rests.
        if (par.contains("method") && par.at("method") == "rsa") c.gravity = false;
        c.radii = make_distribution(distribution_spec_from_json(par.at("distribution").dump()));
        // The seed and the attempts make the radii check exact (a tapped
        // packing has no attempts: its radii are in a new order).
        if (par.contains("seed") && par.at("seed").is_number_unsigned() && doc.contains("attempts") &&
            doc.at("attempts").is_number_unsigned()) {
            c.draws_known = true;
            c.seed = par.at("seed").get<std::uint64_t>();
            c.attempts = doc.at("attempts").get<std::uint64_t>();
        }
    } catch (const InputError& e) {
        c.radii.reset();
        c.radii_not_checked = e.what();
    } catch (const nlohmann::json::exception& e) {
        c.radii.reset();
        c.radii_not_checked = e.what();
    }
    // The rule "stable" checks: a bad angle is an error, not a check skipped.
    const nlohmann::json doc = nlohmann::json::parse(summary_json, nullptr, false);
    if (doc.is_object() && doc.contains("parameters") && doc["parameters"].is_object() &&
        doc["parameters"].contains("rolling_angle")) {
        const nlohmann::json& a = doc["parameters"]["rolling_angle"];
        if (!a.is_number() || !(a.get<double>() >= 0.0 && a.get<double>() < 90.0))
            throw InputError("summary.json: rolling_angle must be a number >= 0 and below 90, got " + a.dump());
        c.rolling_angle = a.get<double>();
    }
    return c;
}

void SummaryChecks::apply(ValidationOptions& options) const {
    options.radii = radii ? &*radii : nullptr;
    options.draws_known = draws_known;
    options.seed = seed;
    options.attempts = attempts;
    options.gravity = gravity;
    options.rolling_angle = rolling_angle;
}

}  // namespace pourpack
