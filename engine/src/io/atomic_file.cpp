// Atomic replacement of a file: write a sibling temporary, fsync it, rename it over the target. POSIX
// rename() within one directory is atomic, so a reader (or a crash) sees either the old file or the
// complete new one, never a mix. See io/atomic_file.hpp for the contract.
#include <sketchform/io/atomic_file.hpp>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <random>
#include <system_error>

namespace sf {
namespace {

namespace fs = std::filesystem;

std::string systemReason(int error) {
    return std::strerror(error);
}

// Closes on scope exit unless released; the error paths below are many and each must not leak the fd.
class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;
    ~FileDescriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    [[nodiscard]] int get() const { return fd_; }
    // Closes now and reports close()'s error: on NFS and some FUSE file systems a failed write only
    // shows up here.
    int close() {
        const int fd = fd_;
        fd_ = -1;
        return ::close(fd) == 0 ? 0 : errno;
    }

private:
    int fd_;
};

// mkstemp() always creates mode 0600, which would silently make a saved project private. Opening with
// O_EXCL under our own unique name keeps mkstemp's no-clobber guarantee but lets the umask (or the
// target's mode, applied later) decide the permissions.
Result<std::pair<fs::path, int>> createTemporaryBeside(const fs::path& target) {
    static std::atomic<unsigned> counter{0};
    std::random_device entropy;
    for (int attempt = 0; attempt < 64; ++attempt) {
        const unsigned salt = entropy() ^ (counter.fetch_add(1) * 2654435761u);
        char suffix[32];
        std::snprintf(suffix, sizeof suffix, ".tmp%ld.%08x", static_cast<long>(::getpid()), salt);
        fs::path candidate = target;
        candidate += suffix;
        const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) return std::pair<fs::path, int>{std::move(candidate), fd};
        if (errno != EEXIST) {
            return fail("cannot create a temporary file beside ", target.string(), ": ", systemReason(errno));
        }
    }
    return fail("cannot create a temporary file beside ", target.string(), ": every unique name was taken");
}

Result<void> writeAll(int fd, std::string_view bytes, const fs::path& temporary) {
    const char* data = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
        const ssize_t written = ::write(fd, data, left);
        if (written < 0) {
            if (errno == EINTR) continue;
            return fail("cannot write ", temporary.string(), ": ", systemReason(errno));
        }
        data += written;
        left -= static_cast<std::size_t>(written);
    }
    return {};
}

// The backup is made by hard link where possible: it costs no copy and the old inode stays intact
// whatever happens to the new file. Linking to a temporary name and renaming it over the old backup
// means an interrupted save never loses the previous backup either. File systems without hard links
// (FAT, some network mounts) get a copy instead.
Result<void> keepBackupOf(const fs::path& target) {
    fs::path backup = target;
    backup += ".bak";
    auto created = createTemporaryBeside(backup);
    if (!created) return created.error();
    const fs::path staging = created->first;
    ::close(created->second);
    ::unlink(staging.c_str());

    if (::link(target.c_str(), staging.c_str()) != 0) {
        std::error_code ec;
        fs::copy_file(target, staging, fs::copy_options::overwrite_existing, ec);
        if (ec) {
            const std::string reason = ec.message();
            fs::remove(staging, ec);
            return fail("cannot keep a backup of ", target.string(), " at ", backup.string(), ": ", reason);
        }
    }
    if (::rename(staging.c_str(), backup.c_str()) != 0) {
        const int error = errno;
        ::unlink(staging.c_str());
        return fail("cannot keep a backup of ", target.string(), " at ", backup.string(), ": ",
                    systemReason(error));
    }
    return {};
}

}  // namespace

Result<void> writeFileAtomically(const fs::path& requested, std::string_view bytes, bool keepBackup) {
    return writeFileAtomically(requested, std::span<const std::string_view>(&bytes, 1), keepBackup);
}

Result<void> writeFileAtomically(const fs::path& requested, std::span<const std::string_view> pieces,
                                 bool keepBackup) {
    // Saving through a symbolic link replaces the file it points to, not the link: people link project
    // files into other folders and expect the link to keep working.
    fs::path path = requested;
    std::error_code ec;
    if (fs::is_symlink(requested, ec)) {
        path = fs::weakly_canonical(requested, ec);
        if (ec) return fail("cannot resolve the link ", requested.string(), ": ", ec.message());
    }

    struct stat existing {};
    const bool targetExists = ::stat(path.c_str(), &existing) == 0;
    if (targetExists && S_ISDIR(existing.st_mode)) {
        return fail("cannot write ", path.string(), ": it is a directory");
    }

    auto created = createTemporaryBeside(path);
    if (!created) return created.error();
    const fs::path temporary = created->first;
    FileDescriptor fd(created->second);
    auto abandon = [&temporary](Error error) {
        ::unlink(temporary.c_str());
        return error;
    };

    if (targetExists) {
        // Best effort: a file whose owner differs cannot be chmod-ed, and that is no reason to fail.
        (void)::fchmod(fd.get(), existing.st_mode & 07777);
    }
    for (const std::string_view bytes : pieces) {
        if (auto written = writeAll(fd.get(), bytes, temporary); !written) return abandon(written.error());
    }
    if (::fsync(fd.get()) != 0) {
        return abandon(fail("cannot flush ", temporary.string(), " to disk: ", systemReason(errno)));
    }
    if (const int error = fd.close(); error != 0) {
        return abandon(fail("cannot write ", temporary.string(), ": ", systemReason(error)));
    }

    if (keepBackup && targetExists) {
        if (auto backedUp = keepBackupOf(path); !backedUp) return abandon(backedUp.error());
    }

    if (::rename(temporary.c_str(), path.c_str()) != 0) {
        return abandon(fail("cannot replace ", path.string(), ": ", systemReason(errno)));
    }

    // The rename is only durable once the directory entry is on disk. Failing here would report an
    // error for a save that did happen, and some file systems refuse fsync on directories, so the
    // result is ignored.
    fs::path directory = path.parent_path();
    if (directory.empty()) directory = ".";
    const int dirFd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (dirFd >= 0) {
        (void)::fsync(dirFd);
        ::close(dirFd);
    }
    return {};
}

Result<std::string> readFile(const fs::path& path, std::size_t maxBytes) {
    FileDescriptor fd(::open(path.c_str(), O_RDONLY | O_CLOEXEC));
    if (fd.get() < 0) return fail("cannot open ", path.string(), ": ", systemReason(errno));

    struct stat info {};
    if (::fstat(fd.get(), &info) != 0) return fail("cannot read ", path.string(), ": ", systemReason(errno));
    if (S_ISDIR(info.st_mode)) return fail("cannot read ", path.string(), ": it is a directory");
    if (S_ISREG(info.st_mode) && static_cast<std::uintmax_t>(info.st_size) > maxBytes) {
        return fail("cannot read ", path.string(), ": it is ", static_cast<std::uintmax_t>(info.st_size),
                    " bytes, more than the limit of ", maxBytes);
    }

    // The size from fstat is only a hint (pipes report 0, and a file can grow while we read), so read
    // until end of file and stop one byte past the limit.
    std::string bytes;
    if (S_ISREG(info.st_mode)) bytes.reserve(static_cast<std::size_t>(info.st_size));
    char buffer[1 << 16];
    for (;;) {
        const ssize_t got = ::read(fd.get(), buffer, sizeof buffer);
        if (got < 0) {
            if (errno == EINTR) continue;
            return fail("cannot read ", path.string(), ": ", systemReason(errno));
        }
        if (got == 0) break;
        if (bytes.size() + static_cast<std::size_t>(got) > maxBytes) {
            return fail("cannot read ", path.string(), ": it is more than the limit of ", maxBytes, " bytes");
        }
        bytes.append(buffer, static_cast<std::size_t>(got));
    }
    return bytes;
}

}  // namespace sf
