#include "sph/parallel/Pstream.hpp"

namespace sph::Pstream {

namespace {
std::unique_ptr<Communicator>& holder() {
    static std::unique_ptr<Communicator> c = std::make_unique<Communicator>();
    return c;
}
}  // namespace

Communicator& comm() { return *holder(); }
void install(std::unique_ptr<Communicator> c) { holder() = std::move(c); }

std::string timeRoot(const std::string& caseDir) {
    return parallel() ? caseDir + "/processor" + std::to_string(rank()) : caseDir;
}

}  // namespace sph::Pstream
