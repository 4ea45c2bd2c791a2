#pragma once
// Domain decomposition by recursive coordinate bisection (RCB): the domain
// box is cut in two along the widest non-periodic extent of the particles,
// at the particle that splits the count in proportion to the parts on each
// side, and each half again until there is one box per subdomain. Periodic
// axes are never cut, so every subdomain spans them and the serial periodic
// neighbour search holds inside each. The result is a function of the
// points alone: every process that computes it gets the same boxes.
#include "sph/neighbours/CellList.hpp"

#include <string>
#include <vector>

namespace sph {

template <int D>
class Decomposition {
public:
    Decomposition() = default;
    // One box, the domain (a serial run, or a single subdomain).
    explicit Decomposition(const Box<D>& domain);
    Decomposition(const std::vector<Vec<D>>& points, int parts, const Box<D>& domain);

    int parts() const { return int(boxes_.size()); }
    const Box<D>& box(int q) const { return boxes_[q]; }
    const Box<D>& domain() const { return domain_; }
    // The subdomain that owns x (the lower side of a cut is x < cut). Points
    // outside the domain go to the box nearest them.
    int owner(const Vec<D>& x) const;
    // Distance from x to subdomain q's box (0 inside; periodic axes count 0).
    Real distance(int q, const Vec<D>& x) const;
    // Subdomains whose boxes come closer than w to q's (q itself excluded), ascending.
    std::vector<int> neighbours(int q, Real w) const;

    // The cuts as a dictionary file (system/decomposeParDict's result, saved
    // with a parallel run's time folders so that a restart resumes them).
    std::string write() const;
    // Reads what write() wrote; the boxes follow from the cuts and the domain.
    static Decomposition read(const std::string& file, const Box<D>& domain);

    // The halo width a run had reached, saved with the cuts where it grows
    // (the water in a soil: its smoothing lengths follow its volume), so that
    // a restart plans the same ghosts; 0: not saved (the liquid's is fixed).
    Real haloWidth() const { return haloWidth_; }
    void setHaloWidth(Real w) { haloWidth_ = w; }

private:
    struct Node {
        int axis = -1;   // -1: a leaf
        Real cut = 0;
        int lower = -1, upper = -1, part = -1;
    };
    void boxesFrom(int node, const Box<D>& box);
    int build(std::vector<Vec<D>>& pts, std::size_t b, std::size_t e, int parts, const Box<D>& box);

    Box<D> domain_;
    std::vector<Node> nodes_;
    std::vector<Box<D>> boxes_;
    int partCounter_ = 0;
    Real haloWidth_ = 0;
};

// system/decomposeParDict: numberOfSubdomains N; method rcb; rebalance f;
struct DecomposeParDict {
    int subdomains = 1;
    std::string method = "rcb";
    // Re-decompose at a neighbour-list build when the largest subdomain holds
    // more than (1 + rebalance) times the mean particle count (0: never).
    double rebalance = 0.2;
    static DecomposeParDict read(const std::string& caseDir);
};

}  // namespace sph
