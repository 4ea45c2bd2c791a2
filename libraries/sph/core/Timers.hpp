#pragma once
// Wall-clock accumulators for the timing breakdown at the end of a run.
#include <chrono>
#include <map>
#include <string>
#include <vector>

namespace sph {

class Timers {
public:
    class Scope {
    public:
        Scope(Timers& t, const char* name) : t_(t), name_(name), start_(std::chrono::steady_clock::now()) {}
        ~Scope() { t_.add(name_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()); }
    private:
        Timers& t_;
        const char* name_;
        std::chrono::steady_clock::time_point start_;
    };
    void add(const std::string& name, double s) {
        auto it = index_.find(name);
        if (it == index_.end()) { index_[name] = entries_.size(); entries_.push_back({name, s}); }
        else entries_[it->second].second += s;
    }
    const std::vector<std::pair<std::string, double>>& entries() const { return entries_; }

private:
    std::map<std::string, std::size_t> index_;
    std::vector<std::pair<std::string, double>> entries_;
};

}  // namespace sph
