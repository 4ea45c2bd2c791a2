// The bad-input matrix (issue 15): for every dictionary of a two-phase case
// (and of a seepageSph case), the usual mistakes each stop the application
// with exit code 1 and one message that names the file and the line, and leave
// every existing time folder byte-identical. The rows are a table: a new
// dictionary or keyword adds its rows to `rows()` (or `seepageRows()`).
#include "../solver/CaseFixture.hpp"

#include <catch2/catch.hpp>

#include <regex>

using namespace sph::test;

namespace {

// A small 2D case with everything soilWaterSph reads: walls, soil, pond,
// partly saturated soil with both laws, Forchheimer drag. One entry per line, so that a row can
// find its line by keyword.
const std::vector<std::pair<std::string, std::string>> baseFiles = {
    {"system/controlDict", header("controlDict") +
                               "application soilWaterSph;\nstartFrom latestTime;\nstartTime 0;\nendTime 0.002;\n"
                               "deltaT 1e-5;\nadjustTimeStep yes;\nmaxCo 0.25;\nwriteControl adjustableRunTime;\n"
                               "writeInterval 0.001;\nwriteFormat ascii;\nlogInterval 100;\n"},
    {"system/sphSchemes", header("sphSchemes") +
                              "kernel WendlandC2;\nsmoothingLength 1.5;\ndensityMethod continuity;\n"
                              "densityDiffusion\n{\n    type Fourtakas;\n    delta 0.1;\n}\n"
                              "viscosity\n{\n    type laminarArtificial;\n    alpha 0.02;\n}\npressureGradient volume;\n"},
    {"system/fillDict", header("fillDict") +
                            "dimension 2;\ndp 0.002;\nregions\n{\n"
                            "    floor\n    {\n        shape box;\n        min (0 -0.006);\n        max (0.02 0);\n"
                            "        phase wall;\n        mode fill;\n    }\n"
                            "    sand\n    {\n        shape box;\n        min (0 0);\n        max (0.02 0.02);\n"
                            "        phase solid;\n        mode fill;\n        porosity 0.4;\n        soilDensity 2600;\n"
                            "        hydraulicConductivity 1e-4;\n    }\n"
                            "    water\n    {\n        shape box;\n        min (0 0.02);\n        max (0.02 0.03);\n"
                            "        phase liquid;\n        mode fill;\n        hydrostatic yes;\n    }\n}\n"},
    {"constant/liquidProperties", header("liquidProperties") + "rho0 1000;\nmu 1e-3;\nc0 10;\nequationOfState\n{\n    type tait;\n    gamma 7;\n}\n"},
    {"constant/g", header("g") + "value (0 -9.81);\n"},
    {"constant/domain", header("domain") + "min (0 -0.006);\nmax (0.02 0.06);\nperiodic (x);\n"},
    {"constant/soilProperties", header("soilProperties") +
                                    "model improved;\nwaterContent\n{\n    thetaR 0.02;\n    thetaS 0.4;\n}\n"
                                    "permeability\n{\n    type vanGenuchtenMualem;\n    psi 2.68;\n    xi 0.5;\n}\n"
                                    "suction\n{\n    type Hazen;\n    C 1.5e-5;\n    D10 1e-4;\n}\n"
                                    "drag\n{\n    type forchheimer;\n    b 0.5;\n}\n"},
};

// seepageSph's case (issue 16): its own dictionaries, system/sphSolution and a
// liquid given by rho0 alone; the rest is soilWaterSph's and checked above.
const std::vector<std::pair<std::string, std::string>> seepageFiles = {
    {"system/controlDict", header("controlDict") +
                               "application seepageSph;\nstartFrom latestTime;\nstartTime 0;\nendTime 20;\n"
                               "deltaT 1;\nadjustTimeStep yes;\nmaxCo 0.25;\nwriteControl adjustableRunTime;\n"
                               "writeInterval 10;\nwriteFormat ascii;\nlogInterval 100;\n"},
    {"system/sphSchemes", header("sphSchemes") + "kernel WendlandC2;\nsmoothingLength 1.5;\n"},
    {"system/sphSolution", header("sphSolution") +
                               "head\n{\n    solver PCG;\n    preconditioner incompleteCholesky;\n    tolerance 1e-10;\n"
                               "    maxIter 5000;\n}\nfreeWater\n{\n    conductivityRatio 1e4;\n    surfaceThreshold 0.85;\n"
                               "    constantLevel no;\n}\n"},
    {"system/fillDict", header("fillDict") +
                            "dimension 2;\ndp 0.002;\nregions\n{\n"
                            "    sample\n    {\n        shape box;\n        min (0 -0.02);\n        max (0.02 0.04);\n"
                            "        phase solid;\n        mode fill;\n        porosity 0.4;\n        soilDensity 2560;\n"
                            "        hydraulicConductivity 5.5e-5;\n    }\n"
                            "    water\n    {\n        shape box;\n        min (0 -0.02);\n        max (0.02 0.1);\n"
                            "        phase liquid;\n        mode fill;\n        hydrostatic yes;\n        poreWater spread;\n    }\n}\n"},
    {"constant/liquidProperties", header("liquidProperties") + "rho0 1000;\nmu 1e-3;\n"},
    {"constant/g", header("g") + "value (0 -9.81);\n"},
    {"constant/domain", header("domain") + "min (0 -0.02);\nmax (0.02 0.16);\nperiodic (x);\noutflow (ymin);\noutflowBuffer 0.02;\n"},
    {"constant/soilProperties", header("soilProperties") + "conductivity\n{\n    type KozenyCarman;\n    n0 0.4;\n    K0 5.5e-5;\n}\n"},
};

enum class Kind { setValue, dropSemicolon, unknownKeyword, missingFile, emptyFile, truncate, removeFile };

struct Row {
    std::string file;    // relative to the case
    std::string key;     // the keyword whose line is changed (dictionary rows)
    int occurrence = 1;  // the key's n-th line in the file
    Kind kind = Kind::setValue;
    std::string value;   // setValue: the new value text
    bool anyLine = false;  // the error may name another line of the file (see the row)
};

std::string describe(const Row& r) {
    const char* k[] = {"value", "missing ';'", "unknown keyword", "missing file", "empty file", "truncated", "removed"};
    return r.file + " " + r.key + (r.occurrence > 1 ? "#" + std::to_string(r.occurrence) : "") + ": " +
           k[static_cast<int>(r.kind)] + (r.kind == Kind::setValue ? " '" + r.value + "'" : "");
}

std::vector<Row> rows() {
    std::vector<Row> t;
    auto values = [&](const std::string& file, const std::string& key, int occ, const std::vector<std::string>& vs) {
        for (const auto& v : vs) t.push_back({file, key, occ, Kind::setValue, v});
    };
    const std::vector<std::string> bad{"-1", "0", "nan", "1e300", "abc"};  // negative, zero, NaN, huge, wrong type
    const std::vector<std::string> badButZero{"-1", "nan", "1e300", "abc"};  // 0 is valid (no diffusion, inviscid)
    const std::string cd = "system/controlDict", sc = "system/sphSchemes", fd = "system/fillDict",
                      lp = "constant/liquidProperties", g = "constant/g", dm = "constant/domain", sp = "constant/soilProperties";
    // Numbers, each with its physical range.
    values(cd, "deltaT", 1, {"-1", "0", "nan", "abc"});  // a huge deltaT is cut by the CFL limit: allowed
    values(cd, "writeInterval", 1, {"-1", "0", "nan", "abc"});
    values(cd, "endTime", 1, {"-1", "0", "nan", "abc"});
    values(cd, "maxCo", 1, bad);
    values(cd, "logInterval", 1, {"-1", "0", "nan", "1e300", "abc"});
    values(sc, "smoothingLength", 1, bad);
    values(sc, "delta", 1, badButZero);
    values(sc, "alpha", 1, badButZero);
    values(fd, "dp", 1, {"-1", "0", "nan", "abc"});
    // A huge dp leaves the first region without a lattice point: the error names that region's line.
    t.push_back({fd, "dp", 1, Kind::setValue, "1e300", true});
    values(fd, "dimension", 1, {"-1", "0", "nan", "1e300", "abc", "4"});
    values(fd, "porosity", 1, {"-1", "0", "1", "nan", "1e300", "abc"});
    values(fd, "soilDensity", 1, bad);
    values(fd, "hydraulicConductivity", 1, bad);
    values(fd, "min", 2, {"(0 nan)", "(0 abc)", "(0)", "0"});
    values(lp, "rho0", 1, bad);
    values(lp, "mu", 1, badButZero);
    values(lp, "c0", 1, bad);
    values(lp, "gamma", 1, bad);
    values(lp, "type", 1, {"noSuchModel"});  // equationOfState
    values(g, "value", 1, {"(0 nan)", "(0 -1e300)", "(0 abc)", "abc", "(0)"});
    values(dm, "max", 1, {"(0.02 nan)", "(0.02 abc)", "(0.02)", "(0.02 -1)"});
    values(sp, "thetaR", 1, {"-1", "nan", "1e300", "abc"});
    values(sp, "thetaS", 1, bad);
    values(sp, "psi", 1, bad);
    values(sp, "xi", 1, {"nan", "1e300", "abc"});
    values(sp, "C", 1, bad);
    values(sp, "D10", 1, bad);
    values(sp, "b", 1, bad);  // drag: b = 0 is darcy, not forchheimer
    // Forchheimer's b and Ergun's grainDiameter together (one line: the error names it).
    values(sp, "b", 1, {"0.5; grainDiameter 1e-3"});
    // Unknown model names.
    values(cd, "startFrom", 1, {"noSuchModel"});
    values(cd, "writeControl", 1, {"noSuchModel"});
    values(cd, "writeFormat", 1, {"noSuchModel"});
    values(sc, "kernel", 1, {"noSuchModel"});
    values(sc, "type", 1, {"noSuchModel"});  // densityDiffusion
    values(sc, "type", 2, {"noSuchModel"});  // viscosity
    values(sc, "pressureGradient", 1, {"noSuchModel"});
    values(fd, "shape", 2, {"noSuchModel"});
    values(fd, "phase", 2, {"noSuchModel"});
    values(fd, "mode", 2, {"noSuchModel"});
    values(sp, "model", 1, {"noSuchModel"});
    values(sp, "type", 1, {"noSuchModel"});  // permeability
    values(sp, "type", 2, {"noSuchModel"});  // suction
    values(sp, "type", 3, {"noSuchModel"});  // drag
    // Syntax: a missing ';' and an unknown keyword in every dictionary.
    for (const auto& [file, key] : std::vector<std::pair<std::string, std::string>>{
             {cd, "endTime"}, {sc, "kernel"}, {fd, "dp"}, {fd, "porosity"}, {lp, "rho0"}, {lp, "gamma"}, {g, "value"}, {dm, "min"},
             {sp, "model"}, {sp, "psi"}, {sp, "b"}}) {
        t.push_back({file, key, 1, Kind::dropSemicolon, ""});
        t.push_back({file, key, 1, Kind::unknownKeyword, ""});
    }
    // Missing and empty files (constant/domain and constant/soilProperties are
    // optional, with documented defaults: only empty).
    for (const auto& f : {cd, sc, fd, lp, g}) t.push_back({f, "", 1, Kind::missingFile, ""});
    for (const auto& f : {cd, sc, fd, lp, g, dm, sp}) t.push_back({f, "", 1, Kind::emptyFile, ""});
    // The latest time folder's particle files: truncated, or one phase missing.
    for (const auto& f : {"0.002/liquid", "0.002/solid", "0.002/wall"}) t.push_back({f, "", 1, Kind::truncate, ""});
    for (const auto& f : {"0.002/liquid", "0.002/solid", "0.002/wall"}) t.push_back({f, "", 1, Kind::removeFile, ""});
    t.push_back({"0.002/time", "", 1, Kind::truncate, ""});
    return t;
}

std::vector<Row> seepageRows() {
    std::vector<Row> t;
    auto values = [&](const std::string& file, const std::string& key, const std::vector<std::string>& vs) {
        for (const auto& v : vs) t.push_back({file, key, 1, Kind::setValue, v});
    };
    const std::string so = "system/sphSolution", lp = "constant/liquidProperties", dm = "constant/domain";
    values(so, "tolerance", {"-1", "0", "nan", "1", "abc"});
    values(so, "maxIter", {"-1", "0", "nan", "abc"});
    values(so, "conductivityRatio", {"-1", "0", "1", "nan", "1e300", "abc"});
    values(so, "surfaceThreshold", {"-1", "0", "1", "nan", "abc"});
    values(so, "constantLevel", {"abc"});
    values(so, "solver", {"noSuchModel"});
    values(so, "preconditioner", {"noSuchModel"});
    values(lp, "rho0", {"-1", "0", "nan", "1e300", "abc"});
    values(dm, "outflowBuffer", {"-1", "0", "nan", "abc"});
    for (const auto& key : {"tolerance", "conductivityRatio"}) {
        t.push_back({so, key, 1, Kind::dropSemicolon, ""});
        t.push_back({so, key, 1, Kind::unknownKeyword, ""});
    }
    t.push_back({so, "", 1, Kind::emptyFile, ""});  // optional, with defaults: only empty
    return t;
}

// 1-based line of the key's n-th occurrence (0: none).
int lineOf(const std::string& text, const std::string& key, int occurrence) {
    std::istringstream in(text);
    std::string l;
    const std::regex re("^\\s*" + key + "\\s.*");
    for (int n = 1; std::getline(in, l); ++n)
        if (std::regex_match(l, re) && --occurrence == 0) return n;
    return 0;
}

// Applies the row to the case; returns the line an error must name (0: any).
int apply(const Row& r, const fs::path& c) {
    const fs::path f = c / r.file;
    switch (r.kind) {
        case Kind::missingFile: fs::remove(f); return 0;
        case Kind::removeFile: fs::remove(f); return 0;
        case Kind::emptyFile: writeText(f, ""); return 0;
        case Kind::truncate: {
            const std::string s = readBytes(f);
            writeText(f, s.substr(0, s.size() / 2));
            return 0;
        }
        default: break;
    }
    const std::string text = readBytes(f);
    const int line = lineOf(text, r.key, r.occurrence);
    REQUIRE(line > 0);
    std::istringstream in(text);
    std::ostringstream out;
    std::string l;
    for (int n = 1; std::getline(in, l); ++n) {
        if (n == line) {
            if (r.kind == Kind::setValue) {  // the text between the keyword and the ';'
                const auto k = l.find(r.key) + r.key.size();
                l = l.substr(0, k) + " " + r.value + l.substr(l.find(';', k));
            }
            if (r.kind == Kind::dropSemicolon) l = l.substr(0, l.rfind(';'));
        }
        out << l << "\n";
        if (n == line && r.kind == Kind::unknownKeyword) out << "bogusKeyword 1;\n";
    }
    writeText(f, out.str());
    if (r.anyLine) return 0;
    return r.kind == Kind::unknownKeyword ? line + 1 : line;
}

// The case, filled and run to its endTime (three time folders); then endTime
// doubled, so that a mistake that is not caught would run and write.
fs::path prepareCase(const TempDir& dir, const std::vector<std::pair<std::string, std::string>>& files, const std::string& solver,
                     const std::vector<std::string>& times, const std::string& endTime, const std::string& later) {
    for (const auto& [f, text] : files) dir.write(f, text);
    const std::string env = defaultThreads() + " ";
    REQUIRE(std::system(("env " + env + "'" SPH_BIN_DIR "/sphFill' -case '" + dir.str() + "' > '" + dir.str() + "/log.fill' 2>&1").c_str()) == 0);
    REQUIRE(std::system(("env " + env + "'" SPH_BIN_DIR "/" + solver + "' -case '" + dir.str() + "' > '" + dir.str() + "/log.run' 2>&1").c_str()) == 0);
    REQUIRE(timeFolderNames(dir.path()) == times);
    std::string cd = dir.read("system/controlDict");
    const std::string from = "endTime " + endTime + ";";
    cd.replace(cd.find(from), from.size(), "endTime " + later + ";");
    dir.write("system/controlDict", cd);
    return dir.path();
}

const fs::path& baseCase() {
    static TempDir dir("badInput");
    static const fs::path p = prepareCase(dir, baseFiles, "soilWaterSph", {"0", "0.001", "0.002"}, "0.002", "0.004");
    return p;
}

const fs::path& seepageCase() {
    static TempDir dir("badInputSeepage");
    static const fs::path p = prepareCase(dir, seepageFiles, "seepageSph", {"0", "10", "20"}, "20", "40");
    return p;
}

std::vector<std::pair<std::string, std::string>> timeFolders(const fs::path& c) {
    std::vector<std::pair<std::string, std::string>> all;
    for (const auto& n : timeFolderNames(c))
        for (auto& [f, bytes] : snapshot(c / n)) all.emplace_back(n + "/" + f, std::move(bytes));
    return all;
}

std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
    return n;
}

// Runs each row on a copy of `base` (the fill's rows with sphFill, the others
// with `solver`); returns the rows that failed, with what they printed.
std::string failedRows(const fs::path& base, const std::vector<Row>& rows, const std::string& solver, int& failed) {
    std::ostringstream report;
    for (const Row& r : rows) {
        TempDir c("badInputRow");
        fs::copy(base, c.path(), fs::copy_options::recursive);
        for (const auto& e : fs::directory_iterator(c.path()))
            if (e.path().filename().string().rfind("log.", 0) == 0) fs::remove(e.path());
        const int line = apply(r, c.path());
        const auto before = timeFolders(c.path());  // as the user left them, the row's change included
        const bool fill = r.file == "system/fillDict";
        const std::string app = fill ? "sphFill' -overwrite" : solver + "'";
        const std::string cmd = "env " + defaultThreads() + " '" SPH_BIN_DIR "/" + app + " -case '" + c.str() + "' > '" + c.str() + "/log.row' 2>&1";
        const int status = std::system(cmd.c_str());
        const int code = (status != -1 && WIFEXITED(status)) ? WEXITSTATUS(status) : -1;
        const std::string out = readBytes(c.path() / "log.row");
        // The message names the file (relative to the case) and, for a changed line, that line
        // (a missing ';' may be reported where the next token stands).
        // A removed phase file is named by the time file that lists it (its line).
        const std::string where = r.kind == Kind::removeFile ? fs::path(r.file).parent_path().string() + "/time" : r.file;
        bool located = out.find(where) != std::string::npos;
        if (r.kind == Kind::removeFile)
            located = located && out.find("'" + fs::path(r.file).filename().string() + "'") != std::string::npos &&
                      std::regex_search(out, std::regex("/time:[0-9]+:"));
        if (line > 0) {
            const bool atLine = out.find(where + ":" + std::to_string(line) + ":") != std::string::npos;
            const bool atNext = r.kind == Kind::dropSemicolon && out.find(where + ":" + std::to_string(line + 1) + ":") != std::string::npos;
            located = located && (atLine || atNext);
        }
        const bool ok = code == 1 && count(out, "FATAL ERROR") == 1 && located && timeFolders(c.path()) == before;
        if (!ok) {
            ++failed;
            const auto pos = out.find("FATAL ERROR");
            report << "\n" << describe(r) << ": exit " << code << ", " << count(out, "FATAL ERROR") << " error(s)"
                          << (located ? "" : ", not located") << (timeFolders(c.path()) == before ? "" : ", TIME FOLDERS CHANGED")
                   << ": " << (pos == std::string::npos ? out.substr(out.size() > 300 ? out.size() - 300 : 0) : out.substr(pos, 300));
        }
    }
    return report.str();
}

}  // namespace

TEST_CASE("bad input: every mistake in every file stops with exit 1, one message naming the file and line, and no time folder touched",
          "[app][input][badInput]") {
    int failed = 0;
    const std::string report = failedRows(baseCase(), rows(), "soilWaterSph", failed);
    INFO(rows().size() << " rows; failed:" << report);
    CHECK(failed == 0);
}

TEST_CASE("bad input: seepageSph's dictionaries, each mistake one message naming the file and line, no time folder touched",
          "[app][input][badInput][seepage]") {
    int failed = 0;
    const std::string report = failedRows(seepageCase(), seepageRows(), "seepageSph", failed);
    INFO(seepageRows().size() << " rows; failed:" << report);
    CHECK(failed == 0);
}
