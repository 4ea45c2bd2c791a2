#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace sph {

// An error in something the user wrote (a dictionary, a particle file, ...).
// what() is one line that starts with the location, compiler style, so the
// user can jump straight to it:
//     "system/controlDict:12: keyword 'endTime': expected a number, got 'abc'"
//     "system/controlDict: keyword 'endTime' is missing ..."        (line 0)
// `msg` is the bare description: the constructor adds the location prefix so
// every thrower gets the same format. The prefix is left out when there is no
// file, and when the line is unknown and msg already says "file '<file>'"
// ("cannot open dictionary file 'case/system/controlDict'").
class InputError : public std::runtime_error {
public:
    explicit InputError(std::string msg, std::string file = "", int line = 0)
        : std::runtime_error(format(msg, file, line)),
          message_(std::move(msg)),
          file_(std::move(file)),
          line_(line) {}

    const std::string& file() const { return file_; }
    int line() const { return line_; }                      // 0 when unknown
    const std::string& message() const { return message_; }  // without the location

    static std::string format(const std::string& msg, const std::string& file, int line) {
        if (file.empty()) return msg;
        if (line > 0) return file + ":" + std::to_string(line) + ": " + msg;
        if (msg.find("file '" + file + "'") != std::string::npos) return msg;
        return file + ": " + msg;
    }

private:
    std::string message_;
    std::string file_;
    int line_;
};

}  // namespace sph
