// The MPI communicator behind Pstream (OpenMPI from Debian): collective
// reductions and gathers on MPI_COMM_WORLD, and the halo's point-to-point
// exchange (sizes first, then the bytes) with the neighbouring subdomains only.
#include "sph/parallel/Pstream.hpp"
#include "sph/parallel/StartParallel.hpp"

#include <mpi.h>

#include <cstdlib>
#include <iostream>
#include <numeric>

namespace sph {

namespace {

class MpiCommunicator final : public Communicator {
public:
    MpiCommunicator(int& argc, char**& argv) {
        int ready = 0;
        MPI_Initialized(&ready);
        if (!ready) MPI_Init(&argc, &argv);
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
    }
    ~MpiCommunicator() override {
        int done = 0;
        MPI_Finalized(&done);
        if (!done) MPI_Finalize();
    }
    int rank() const override { return rank_; }
    int size() const override { return size_; }
    std::string name() const override { return "MPI"; }

    void allReduce(double* v, int n, Op op) override {
        const MPI_Op o = op == Op::min ? MPI_MIN : op == Op::max ? MPI_MAX : MPI_SUM;
        MPI_Allreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, o, MPI_COMM_WORLD);
    }
    std::vector<double> allGather(const std::vector<double>& mine) override {
        int n = int(mine.size());
        std::vector<int> counts(size_), displ(size_, 0);
        MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
        for (int r = 1; r < size_; ++r) displ[r] = displ[r - 1] + counts[r - 1];
        std::vector<double> all(std::size_t(displ.back() + counts.back()));
        MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), displ.data(), MPI_DOUBLE, MPI_COMM_WORLD);
        return all;
    }
    std::vector<Bytes> exchange(const std::vector<int>& peers, const std::vector<Bytes>& send) override {
        const std::size_t K = peers.size();
        std::vector<unsigned long long> outSize(K), inSize(K);
        std::vector<MPI_Request> req(2 * K);
        for (std::size_t k = 0; k < K; ++k) {
            outSize[k] = send[k].size();
            MPI_Irecv(&inSize[k], 1, MPI_UNSIGNED_LONG_LONG, peers[k], 1, MPI_COMM_WORLD, &req[k]);
            MPI_Isend(&outSize[k], 1, MPI_UNSIGNED_LONG_LONG, peers[k], 1, MPI_COMM_WORLD, &req[K + k]);
        }
        MPI_Waitall(int(2 * K), req.data(), MPI_STATUSES_IGNORE);
        std::vector<Bytes> in(K);
        for (std::size_t k = 0; k < K; ++k) {
            in[k].resize(inSize[k]);
            MPI_Irecv(in[k].data(), int(inSize[k]), MPI_CHAR, peers[k], 2, MPI_COMM_WORLD, &req[k]);
            MPI_Isend(send[k].data(), int(send[k].size()), MPI_CHAR, peers[k], 2, MPI_COMM_WORLD, &req[K + k]);
        }
        MPI_Waitall(int(2 * K), req.data(), MPI_STATUSES_IGNORE);
        return in;
    }
    std::vector<Bytes> allToAll(const std::vector<Bytes>& send) override {
        std::vector<int> outSize(size_), inSize(size_), outDispl(size_, 0), inDispl(size_, 0);
        for (int r = 0; r < size_; ++r) outSize[r] = int(send[r].size());
        MPI_Alltoall(outSize.data(), 1, MPI_INT, inSize.data(), 1, MPI_INT, MPI_COMM_WORLD);
        Bytes out;
        for (int r = 0; r < size_; ++r) {
            if (r) { outDispl[r] = outDispl[r - 1] + outSize[r - 1]; inDispl[r] = inDispl[r - 1] + inSize[r - 1]; }
            out.insert(out.end(), send[r].begin(), send[r].end());
        }
        Bytes in(std::size_t(inDispl.back() + inSize.back()));
        MPI_Alltoallv(out.data(), outSize.data(), outDispl.data(), MPI_CHAR, in.data(), inSize.data(), inDispl.data(), MPI_CHAR,
                      MPI_COMM_WORLD);
        std::vector<Bytes> parts(size_);
        for (int r = 0; r < size_; ++r) parts[r].assign(in.begin() + inDispl[r], in.begin() + inDispl[r] + inSize[r]);
        return parts;
    }
    std::vector<Bytes> allGatherBytes(const Bytes& mine) override {
        int n = int(mine.size());
        std::vector<int> counts(size_), displ(size_, 0);
        MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
        for (int r = 1; r < size_; ++r) displ[r] = displ[r - 1] + counts[r - 1];
        Bytes all(std::size_t(displ.back() + counts.back()));
        MPI_Allgatherv(mine.data(), n, MPI_CHAR, all.data(), counts.data(), displ.data(), MPI_CHAR, MPI_COMM_WORLD);
        std::vector<Bytes> parts(size_);
        for (int r = 0; r < size_; ++r) parts[r].assign(all.begin() + displ[r], all.begin() + displ[r] + counts[r]);
        return parts;
    }
    std::vector<Bytes> gather(const Bytes& mine, int root) override {
        int n = int(mine.size());
        std::vector<int> counts(size_), displ(size_, 0);
        MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, root, MPI_COMM_WORLD);
        Bytes all;
        if (rank_ == root) {
            for (int r = 1; r < size_; ++r) displ[r] = displ[r - 1] + counts[r - 1];
            all.resize(std::size_t(displ.back() + counts.back()));
        }
        MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), counts.data(), displ.data(), MPI_CHAR, root, MPI_COMM_WORLD);
        std::vector<Bytes> parts;
        if (rank_ != root) return parts;
        parts.resize(size_);
        for (int r = 0; r < size_; ++r) parts[r].assign(all.begin() + displ[r], all.begin() + displ[r] + counts[r]);
        return parts;
    }
    void abort(int code) override {
        std::cerr << std::flush;
        MPI_Abort(MPI_COMM_WORLD, code);
    }

private:
    int rank_ = 0, size_ = 1;
};

}  // namespace

void startParallel(int& argc, char**& argv) {
    auto c = std::make_unique<MpiCommunicator>(argc, argv);
    // The master speaks for the run (OpenFOAM's convention).
    if (c->rank() != 0) std::cout.rdbuf(nullptr);
    Pstream::install(std::move(c));
}
bool parallelBuilt() { return true; }

}  // namespace sph
