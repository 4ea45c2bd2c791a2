#include "sph/geometry/FillSpec.hpp"

#include "sph/geometry/Shape.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

bool FillSpec::needsLiquidProperties() const {
    return std::any_of(regions.begin(), regions.end(), [](const RegionSpec& r) {
        // Walls alone (a dry soil's) take the liquid's rho0 only when the case has the file (readEnvironment).
        return r.phase == Phase::liquid || r.soil.fromPermeability();  // K = kappa rho0 |g| / mu
    });
}

bool FillSpec::needsGravity() const {
    return std::any_of(regions.begin(), regions.end(),
                       [](const RegionSpec& r) { return r.hydrostatic || r.soil.fromPermeability(); });
}

int defaultWallLayers(Real smoothingLength) {
    return std::max(1, static_cast<int>(std::ceil(2 * smoothingLength - 1e-9)));
}

namespace {

// Names the time-folder format already uses for the standard fields.
bool reservedField(const std::string& n) {
    static const std::vector<std::string> names{"id", "position", "velocity", "acceleration",
                                                "density", "mass", "pressure"};
    return std::find(names.begin(), names.end(), n) != names.end();
}

bool isSoilField(const std::string& n) {
    return n == soilField::porosity || n == soilField::soilDensity || n == soilField::conductivity;
}

RegionSpec readRegion(const Dictionary& r, const std::string& name, int dim) {
    RegionSpec s;
    s.name = name;
    s.dict = r;
    s.shape = r.getWord("shape", shapeNames());
    const std::string phase = r.getWord("phase", {"liquid", "solid", "wall"});
    s.phase = phase == "liquid" ? Phase::liquid : phase == "solid" ? Phase::solid : Phase::wall;
    s.mode = r.getWord("mode", {"fill", "wallLayers"}) == "fill" ? FillMode::fill : FillMode::wallLayers;
    s.keep = r.getOrDefault<bool>("keep", false);
    s.hydrostatic = r.getOrDefault<bool>("hydrostatic", false);
    if (s.hydrostatic && s.phase != Phase::liquid) r.fail("hydrostatic", "is only for liquid regions");
    if (s.hydrostatic && s.mode != FillMode::fill) r.fail("hydrostatic", "needs mode fill");
    if (r.found("poreWater")) {
        if (s.phase != Phase::liquid) r.fail("poreWater", "is only for liquid regions");
        s.spreadPoreWater = r.getWord("poreWater", {"lattice", "spread"}) == "spread";
    }
    s.maxPoreSpacing = dim == 3 ? 1.5 : 2;
    if (r.found("maxPoreSpacing")) {
        if (!s.spreadPoreWater) r.fail("maxPoreSpacing", "needs poreWater spread");
        s.maxPoreSpacing = r.get<double>("maxPoreSpacing");
        if (!(s.maxPoreSpacing >= 1 && s.maxPoreSpacing <= 10))
            r.fail("maxPoreSpacing", "must be in [1, 10] (a multiple of dp; 1 gives the soil's lattice)");
    }
    if (r.found("saturation")) {
        if (s.phase != Phase::liquid) r.fail("saturation", "is only for liquid regions (the share of a soil's pores the water fills)");
        s.saturation = r.get<double>("saturation");
        if (!(s.saturation > 0 && s.saturation <= 1))
            r.fail("saturation", "must be in (0, 1] (1: saturated; below 1 a moist soil, which needs waterContent and suction in constant/soilProperties)");
        if (s.saturation < 1 && s.hydrostatic)
            r.fail("saturation", "a moist soil's water is held by suction, not under a hydrostatic pressure: give hydrostatic no (or saturation 1)");
    }
    if (r.found("jitter")) {
        if (s.phase == Phase::wall) r.fail("jitter", "is only for liquid and solid regions (walls stay on their lattice)");
        s.jitter = r.get<double>("jitter");
        if (!(s.jitter >= 0 && s.jitter < 0.5))
            r.fail("jitter", "must be in [0, 0.5) (a fraction of dp: every particle stays inside its lattice cell)");
    }
    if (r.found("jitterSeed")) {
        if (!r.found("jitter")) r.fail("jitterSeed", "needs jitter");
        const int seed = r.get<int>("jitterSeed");
        if (seed < 0) r.fail("jitterSeed", "must be >= 0");
        s.jitterSeed = static_cast<unsigned>(seed);
    }
    s.velocity = r.getOrDefault<std::vector<double>>("velocity", std::vector<double>(dim, 0.0));
    if (int(s.velocity.size()) != dim)
        r.fail("velocity", "expected " + std::to_string(dim) + " components (the case is " + std::to_string(dim) +
                               "D), got " + std::to_string(s.velocity.size()));
    if (s.phase == Phase::solid) {
        if (r.found("density"))
            r.fail("density", "is not used for solid regions: give porosity and soilDensity (the dry density "
                              "rho_s (1 - n) sets density and mass)");
        s.soil = readSoilSpec(r);
    } else {
        if (r.found("density"))
            r.fail("density", "is only for solid regions; liquid and wall particles take rho0 from constant/liquidProperties");
        for (const auto& k : soilKeys())
            if (r.found(k)) r.fail(k, "is only for solid regions (phase solid)");
    }
    if (const Dictionary* f = r.subDictPtr("fields")) {
        for (const auto& k : f->keys()) {
            if (f->isDict(k)) f->fail(k, "expected a number (the field's initial value)");
            if (reservedField(k)) f->fail(k, "is a standard particle field; choose another name");
            if (s.phase == Phase::solid && isSoilField(k))
                f->fail(k, "is set from the region's porosity, soilDensity and permeability; give those instead");
            s.fields.emplace_back(k, f->get<double>(k));
        }
    } else if (r.found("fields")) {
        r.fail("fields", "expected a sub-dictionary { name value; ... }");
    }
    return s;
}

}  // namespace

FillSpec readFillSpec(const Dictionary& d, Real smoothingLength) {
    d.checkKeys({"dimension", "dp", "wallLayers", "regions", "libs"});  // libs: loaded by the caller (sphFill) first
    FillSpec s;
    s.dimension = d.get<int>("dimension");
    if (s.dimension != 2 && s.dimension != 3) d.fail("dimension", "must be 2 or 3");
    s.dp = d.getPositive("dp");
    if (d.found("wallLayers")) {
        s.wallLayers = d.get<int>("wallLayers");
        if (s.wallLayers < 1) d.fail("wallLayers", "must be >= 1");
    } else {
        s.wallLayers = defaultWallLayers(smoothingLength);
    }
    if (!d.isDict("regions"))
        d.fail("regions", d.found("regions") ? "expected a sub-dictionary of regions { name { shape ...; } ... }"
                                             : "is missing: give at least one region");
    const Dictionary& regions = d.subDict("regions");
    for (const auto& name : regions.keys()) {
        if (!regions.isDict(name)) regions.fail(name, "expected a region sub-dictionary { shape ...; phase ...; mode ...; }");
        s.regions.push_back(readRegion(regions.subDict(name), name, s.dimension));
    }
    if (s.regions.empty()) throw d.errorAt("regions", "regions is empty: give at least one region");
    return s;
}

}  // namespace sph
