// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/file_access.h"

#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <filesystem>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace furrow {

namespace {

// std::error_code's message is thread-safe, unlike std::strerror.
std::string systemReason(int error) { return std::error_code(error, std::generic_category()).message(); }

Problem fileProblem(ProblemCode code, const std::string &path, std::string detail = {}, std::vector<double> values = {})
{
    Problem p {code};
    p.file = path;
    p.detail = std::move(detail);
    p.values = std::move(values);
    return p;
}

// Closes a POSIX file descriptor when it goes out of scope.
class Descriptor {
public:
    explicit Descriptor(int fd) : fd_(fd) {}
    Descriptor(const Descriptor &) = delete;
    Descriptor &operator=(const Descriptor &) = delete;
    ~Descriptor() { reset(); }
    int get() const { return fd_; }
    bool valid() const { return fd_ >= 0; }
    // Closes now and reports the error close() gives (it can be the first sign of a full disk).
    int reset()
    {
        int error = 0;
        if (fd_ >= 0 && ::close(fd_) != 0)
            error = errno;
        fd_ = -1;
        return error;
    }

private:
    int fd_;
};

std::string temporaryName(const std::filesystem::path &target)
{
    static std::atomic<unsigned> counter {0};
    const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
    const std::string suffix = std::to_string(::getpid()) + "-" + std::to_string(counter++) + "-"
                             + std::to_string(static_cast<unsigned long long>(ticks) % 1'000'000'007ULL);
    // Hidden, beside the target: rename() is only atomic within one file system.
    return (target.parent_path() / ("." + target.filename().string() + ".tmp-" + suffix)).string();
}

} // namespace

Expected<std::string, Problem> readFileContents(const std::string &path, std::uintmax_t limit)
{
    // O_NONBLOCK: opening a named pipe must not wait for a writer.
    Descriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
    if (!fd.valid())
        return fileProblem(ProblemCode::FileUnreadable, path, systemReason(errno));
    struct stat info {};
    if (::fstat(fd.get(), &info) != 0)
        return fileProblem(ProblemCode::FileUnreadable, path, systemReason(errno));
    if (S_ISDIR(info.st_mode))
        return fileProblem(ProblemCode::FileUnreadable, path, systemReason(EISDIR));
    if (!S_ISREG(info.st_mode))
        return fileProblem(ProblemCode::FileUnreadable, path, "not a regular file");
    if (std::uintmax_t(info.st_size) > limit)
        return fileProblem(ProblemCode::FileTooLarge, path, {}, {double(info.st_size), double(limit)});

    std::string contents;
    contents.resize(std::size_t(info.st_size));
    std::size_t filled = 0;
    while (true) {
        if (filled == contents.size()) {
            // The file may have grown since fstat; read on, but never past the limit.
            if (contents.size() > limit)
                return fileProblem(ProblemCode::FileTooLarge, path, {}, {double(contents.size()), double(limit)});
            contents.resize(std::max<std::size_t>(contents.size() * 2, 4096));
        }
        const ssize_t n = ::read(fd.get(), contents.data() + filled, contents.size() - filled);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return fileProblem(ProblemCode::FileUnreadable, path, systemReason(errno));
        }
        if (n == 0)
            break;
        filled += std::size_t(n);
    }
    contents.resize(filled);
    if (filled > limit)
        return fileProblem(ProblemCode::FileTooLarge, path, {}, {double(filled), double(limit)});
    return contents;
}

Problems writeFileAtomically(const std::string &path, std::string_view contents)
{
    namespace fs = std::filesystem;
    std::error_code ec;
    fs::path target(path);
    // Write through a symbolic link, not over it.
    if (fs::is_symlink(target, ec)) {
        const fs::path resolved = fs::canonical(target, ec);
        if (!ec)
            target = resolved;
    }
    if (target.filename().empty())
        return {fileProblem(ProblemCode::FileWriteFailed, path, systemReason(EISDIR))};
    if (target.parent_path().empty())
        target = fs::path(".") / target;

    std::string temporary;
    int fdValue = -1;
    for (int attempt = 0; attempt < 100 && fdValue < 0; ++attempt) {
        temporary = temporaryName(target);
        fdValue = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fdValue < 0 && errno != EEXIST)
            return {fileProblem(ProblemCode::FileWriteFailed, path, systemReason(errno))};
    }
    if (fdValue < 0)
        return {fileProblem(ProblemCode::FileWriteFailed, path, systemReason(EEXIST))};
    Descriptor fd(fdValue);
    auto failWith = [&](int error) {
        fd.reset();
        ::unlink(temporary.c_str());
        return Problems {fileProblem(ProblemCode::FileWriteFailed, path, systemReason(error))};
    };

    // Keep the permissions of the file being replaced.
    struct stat old {};
    if (::stat(target.c_str(), &old) == 0) {
        if (S_ISDIR(old.st_mode))
            return failWith(EISDIR);
        ::fchmod(fd.get(), old.st_mode & 07777);
    }

    std::size_t written = 0;
    while (written < contents.size()) {
        const ssize_t n = ::write(fd.get(), contents.data() + written, contents.size() - written);
        if (n < 0) {
            if (errno == EINTR)
                continue;
            return failWith(errno);
        }
        written += std::size_t(n);
    }
    if (::fsync(fd.get()) != 0)
        return failWith(errno);
    if (const int error = fd.reset(); error != 0)
        return failWith(error);
    if (::rename(temporary.c_str(), target.c_str()) != 0)
        return failWith(errno);
    // Make the rename itself durable; a failure here no longer endangers either version.
    Descriptor directory(::open(target.parent_path().c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC));
    if (directory.valid())
        ::fsync(directory.get());
    return {};
}

std::string fileStem(const std::string &path) { return std::filesystem::path(path).stem().string(); }

std::string fileExtension(const std::string &path)
{
    std::string extension = std::filesystem::path(path).extension().string();
    for (char &c : extension)
        c = char(std::tolower((unsigned char)c));
    return extension;
}

} // namespace furrow
