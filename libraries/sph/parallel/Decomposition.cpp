#include "sph/parallel/Decomposition.hpp"

#include "sph/dictionary/Dictionary.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace sph {

template <int D>
Decomposition<D>::Decomposition(const Box<D>& domain) : domain_(domain) {
    nodes_.push_back({-1, 0, -1, -1, 0});
    boxes_.push_back(domain);
}

template <int D>
Decomposition<D>::Decomposition(const std::vector<Vec<D>>& points, int parts, const Box<D>& domain) : domain_(domain) {
    if (parts < 1) throw std::invalid_argument("a decomposition needs at least one subdomain");
    std::vector<Vec<D>> pts = points;
    boxes_.resize(parts);
    partCounter_ = 0;  // leaves are numbered left to right: part q is the q-th leaf
    build(pts, 0, pts.size(), parts, domain);
}

template <int D>
int Decomposition<D>::build(std::vector<Vec<D>>& pts, std::size_t b, std::size_t e, int parts, const Box<D>& box) {
    const int me = int(nodes_.size());
    nodes_.emplace_back();
    if (parts == 1) {
        nodes_[me].part = partCounter_;
        boxes_[partCounter_++] = box;
        return me;
    }
    // The widest non-periodic extent of the points (of the box when it holds none).
    Vec<D> lo = box.hi, hi = box.lo;
    for (std::size_t k = b; k < e; ++k) { lo = lo.cwiseMin(pts[k]); hi = hi.cwiseMax(pts[k]); }
    if (b == e) { lo = box.lo; hi = box.hi; }
    int axis = -1;
    Real widest = -1;
    for (int d = 0; d < D; ++d)
        if (!box.periodic[d] && hi[d] - lo[d] > widest) { widest = hi[d] - lo[d]; axis = d; }
    if (axis < 0) throw std::invalid_argument("every axis of the domain is periodic: recursive bisection has no axis to cut");
    const int lowerParts = parts / 2;
    const std::size_t n = e - b;
    const std::size_t k = std::size_t(std::llround(double(n) * lowerParts / parts));
    Real cut;
    if (n == 0 || k == 0 || k == n) {
        cut = box.lo[axis] + (box.hi[axis] - box.lo[axis]) * Real(lowerParts) / parts;
        if (n > 0 && k == 0) cut = std::min(cut, lo[axis]);
    } else {
        std::nth_element(pts.begin() + b, pts.begin() + b + k, pts.begin() + e,
                         [axis](const Vec<D>& a, const Vec<D>& c) { return a[axis] < c[axis]; });
        const Real upperFirst = pts[b + k][axis];
        Real lowerLast = pts[b][axis];
        for (std::size_t j = b; j < b + k; ++j) lowerLast = std::max(lowerLast, pts[j][axis]);
        cut = Real(0.5) * (lowerLast + upperFirst);
    }
    // Points below the cut first (a stable rule: x < cut).
    const auto mid = std::partition(pts.begin() + b, pts.begin() + e, [axis, cut](const Vec<D>& x) { return x[axis] < cut; });
    const std::size_t m = std::size_t(mid - pts.begin());
    Box<D> lower = box, upper = box;
    lower.hi[axis] = cut;
    upper.lo[axis] = cut;
    nodes_[me].axis = axis;
    nodes_[me].cut = cut;
    const int l = build(pts, b, m, lowerParts, lower);
    const int u = build(pts, m, e, parts - lowerParts, upper);
    nodes_[me].lower = l;
    nodes_[me].upper = u;
    return me;
}

template <int D>
int Decomposition<D>::owner(const Vec<D>& x) const {
    int k = 0;
    while (nodes_[k].axis >= 0) k = x[nodes_[k].axis] < nodes_[k].cut ? nodes_[k].lower : nodes_[k].upper;
    return nodes_[k].part;
}

template <int D>
Real Decomposition<D>::distance(int q, const Vec<D>& x) const {
    const Box<D>& bx = boxes_[q];
    Real d2 = 0;
    for (int d = 0; d < D; ++d) {
        if (bx.periodic[d]) continue;
        const Real g = std::max({bx.lo[d] - x[d], x[d] - bx.hi[d], Real(0)});
        d2 += g * g;
    }
    return std::sqrt(d2);
}

template <int D>
std::vector<int> Decomposition<D>::neighbours(int q, Real w) const {
    std::vector<int> out;
    const Box<D>& a = boxes_[q];
    for (int r = 0; r < parts(); ++r) {
        if (r == q) continue;
        const Box<D>& c = boxes_[r];
        Real d2 = 0;
        for (int d = 0; d < D; ++d) {
            if (a.periodic[d]) continue;
            const Real g = std::max({c.lo[d] - a.hi[d], a.lo[d] - c.hi[d], Real(0)});
            d2 += g * g;
        }
        if (d2 < w * w) out.push_back(r);
    }
    return out;
}

template <int D>
std::string Decomposition<D>::write() const {
    std::ostringstream o;
    o << std::setprecision(17)
      << "FoamFile\n{\n    version     2.0;\n    format      ascii;\n    class       dictionary;\n    object      decomposition;\n}\n"
      << "// Recursive bisection: per node (axis cut lower upper part); axis -1 is a leaf (subdomain 'part').\n"
      << "subdomains  " << parts() << ";\nnodes\n(\n";
    for (const auto& n : nodes_) o << "    (" << n.axis << " " << n.cut << " " << n.lower << " " << n.upper << " " << n.part << ")\n";
    o << ");\n";
    if (haloWidth_ > 0) o << "haloWidth   " << haloWidth_ << ";\n";
    return o.str();
}

template <int D>
Decomposition<D> Decomposition<D>::read(const std::string& file, const Box<D>& domain) {
    const Dictionary d = Dictionary::fromFile(file);
    Decomposition<D> r;
    r.domain_ = domain;
    const int parts = int(d.get<double>("subdomains"));
    const auto rows = d.get<std::vector<std::vector<double>>>("nodes");
    for (const auto& row : rows) {
        if (row.size() != 5) d.fail("nodes", "each node is (axis cut lower upper part)");
        r.nodes_.push_back({int(row[0]), row[1], int(row[2]), int(row[3]), int(row[4])});
    }
    const int N = int(r.nodes_.size());
    for (const auto& n : r.nodes_) {
        const bool leaf = n.axis < 0;
        if (leaf ? (n.part < 0 || n.part >= parts) : (n.axis >= D || n.lower <= 0 || n.lower >= N || n.upper <= 0 || n.upper >= N))
            d.fail("nodes", "is not a bisection tree of " + std::to_string(parts) + " subdomains");
    }
    if (parts < 1 || N != 2 * parts - 1) d.fail("nodes", "a bisection of " + std::to_string(parts) + " subdomains has " + std::to_string(2 * parts - 1) + " nodes");
    r.boxes_.resize(parts);
    r.boxesFrom(0, domain);
    r.haloWidth_ = d.getOrDefault<double>("haloWidth", 0);
    if (!(r.haloWidth_ >= 0)) d.fail("haloWidth", "must be >= 0 (a length, m)");
    return r;
}

template <int D>
void Decomposition<D>::boxesFrom(int node, const Box<D>& box) {
    const Node& n = nodes_[node];
    if (n.axis < 0) { boxes_[n.part] = box; return; }
    Box<D> lower = box, upper = box;
    lower.hi[n.axis] = n.cut;
    upper.lo[n.axis] = n.cut;
    boxesFrom(n.lower, lower);
    boxesFrom(n.upper, upper);
}

DecomposeParDict DecomposeParDict::read(const std::string& caseDir) {
    const std::string f = caseDir + "/system/decomposeParDict";
    if (!std::filesystem::exists(f))
        throw InputError("a parallel run needs system/decomposeParDict (numberOfSubdomains N; method rcb;)", f, 0);
    const Dictionary d = Dictionary::fromFile(f);
    d.checkKeys({"numberOfSubdomains", "method", "rebalance"});
    DecomposeParDict r;
    const double n = d.get<double>("numberOfSubdomains");
    if (!(n >= 1) || n != std::floor(n) || n > 1e6) d.fail("numberOfSubdomains", "must be a whole number of at least 1");
    r.subdomains = int(n);
    r.method = d.getWordOrDefault("method", {"rcb"}, "rcb");
    r.rebalance = d.getOrDefault<double>("rebalance", 0.2);
    if (!(r.rebalance >= 0)) d.fail("rebalance", "must be >= 0 (the allowed excess of the largest subdomain over the mean; 0: never)");
    return r;
}

template class Decomposition<2>;
template class Decomposition<3>;

}  // namespace sph
