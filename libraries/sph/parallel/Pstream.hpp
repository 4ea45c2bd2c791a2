#pragma once
// The processes of a run and how they talk (OpenFOAM's Pstream in spirit).
// A serial run has one process and every call is the identity; `-parallel`
// under mpirun installs the MPI implementation (libraries/sphMpi). The core
// library never includes MPI: it calls these per step, never per pair.
#include <memory>
#include <string>
#include <vector>

namespace sph {

using Bytes = std::vector<char>;

class Communicator {
public:
    virtual ~Communicator() = default;
    virtual int rank() const { return 0; }
    virtual int size() const { return 1; }
    enum class Op { min, max, sum };
    // In place, over every process.
    virtual void allReduce(double* values, int n, Op) { (void)values; (void)n; }
    // Every process's values, in rank order.
    virtual std::vector<double> allGather(const std::vector<double>& mine) { return mine; }
    // Each process sends send[k] to peers[k] and returns what each peer sent it
    // (the peer relation must be symmetric).
    virtual std::vector<Bytes> exchange(const std::vector<int>& peers, const std::vector<Bytes>& send) {
        (void)peers;
        return std::vector<Bytes>(send.size());
    }
    // send[r] goes to rank r; returns what every rank sent to this one, by rank.
    virtual std::vector<Bytes> allToAll(const std::vector<Bytes>& send) { return send; }
    // Every process's bytes, in rank order, on every process.
    virtual std::vector<Bytes> allGatherBytes(const Bytes& mine) { return {mine}; }
    // The root receives every process's bytes in rank order; the others an empty list.
    virtual std::vector<Bytes> gather(const Bytes& mine, int root) { (void)root; return {mine}; }
    // Ends every process of the run (an error on one must not leave the others waiting).
    virtual void abort(int code) { (void)code; }
    virtual std::string name() const { return "serial"; }
};

namespace Pstream {

// The run's communicator (serial until one is installed).
Communicator& comm();
void install(std::unique_ptr<Communicator> c);
inline bool parallel() { return comm().size() > 1 || comm().name() != "serial"; }
inline int rank() { return comm().rank(); }
inline int nProcs() { return comm().size(); }
inline bool master() { return comm().rank() == 0; }

inline double min(double v) { comm().allReduce(&v, 1, Communicator::Op::min); return v; }
inline double max(double v) { comm().allReduce(&v, 1, Communicator::Op::max); return v; }
inline double sum(double v) { comm().allReduce(&v, 1, Communicator::Op::sum); return v; }
inline bool any(bool b) { return max(b ? 1.0 : 0.0) > 0; }

// processor<rank> under the case in a parallel run; the case itself otherwise.
std::string timeRoot(const std::string& caseDir);

}  // namespace Pstream

}  // namespace sph
