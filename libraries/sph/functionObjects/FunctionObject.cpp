#include "sph/functionObjects/FunctionObject.hpp"

#include "sph/dictionary/Dictionary.hpp"
#include "sph/dictionary/InputError.hpp"

#include <cmath>
#include <filesystem>

namespace sph {

template <int D>
FunctionObject<D>::FunctionObject(std::string name, const Dictionary& dict, const std::string& caseDir,
                                  const std::string& startTimeName)
    : name_(std::move(name)), dir_(caseDir + "/postProcessing/" + name_ + "/" + startTimeName) {
    const std::string dflt = dict.found("writeInterval") ? "runTime" : "writeTime";
    const auto c = dict.getWordOrDefault("writeControl", {"timeStep", "runTime", "writeTime"}, dflt);
    control_ = c == "timeStep" ? Control::timeStep : c == "runTime" ? Control::runTime : Control::writeTime;
    if (control_ != Control::writeTime) interval_ = dict.getPositive("writeInterval");
}

template <int D>
bool FunctionObject<D>::due(double t, long index, bool writeTime) {
    switch (control_) {
        case Control::writeTime: return writeTime;
        case Control::timeStep: return !writeTime && index % long(interval_) == 0;
        case Control::runTime:
            if (writeTime && nextTime_ >= 0) return false;
            if (nextTime_ < 0 || t >= nextTime_ - 1e-12 * std::max(1.0, t)) {
                nextTime_ = (std::floor(t / interval_ + 1e-9) + 1) * interval_;
                return true;
            }
            return false;
    }
    return false;
}

template <int D>
std::ofstream& FunctionObject<D>::output(const std::string& header, const std::string& file) {
    if (!out_.is_open()) {
        std::filesystem::create_directories(dir_);
        const std::string path = dir_ + "/" + (file.empty() ? name_ + ".dat" : file);
        out_.open(path);
        if (!out_) throw InputError("cannot write '" + path + "'", path, 0);
        out_ << header;
        if (!header.empty() && header.back() != '\n') out_ << '\n';
        out_.precision(10);
    }
    return out_;
}

template class FunctionObject<2>;
template class FunctionObject<3>;

}  // namespace sph
