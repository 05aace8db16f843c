// io/file.cpp — whole-file reading and atomic writing (ccm/io.hpp, "Files").
//
// C stdio only (no <iostream> in the library). Messages name the path and the OS reason; the
// reason text comes from std::generic_category(), which is thread-safe where strerror() is not
// guaranteed to be.
//
// SPDX-License-Identifier: MIT
#include "ccm/detail/fp_contract_off.hpp"  // first of all: no FMA contraction, see there

#include "ccm/io.hpp"
#include "io/io_internal.hpp"

#include <cerrno>
#include <cstdio>
#include <new>
#include <system_error>
#include <vector>

namespace ccm {

namespace {

std::string os_reason(int err) {
    if (err == 0) return "unknown error";
    return std::generic_category().message(err);
}

// Closes the FILE on every return path (no exceptions, but many early returns).
struct FileCloser {
    std::FILE* f;
    ~FileCloser() {
        if (f) std::fclose(f);
    }
};

// Reserves room for `size` bytes when the vector can hold them. A hint only: when the memory
// cannot be had (built with exceptions: bad_alloc), the reads that follow grow the vector as
// they would have without it.
void reserve_hint(std::vector<std::uint8_t>& bytes, long size) {
    if (size <= 0 || static_cast<unsigned long>(size) > bytes.max_size()) return;
#if defined(__cpp_exceptions)
    try {
        bytes.reserve(static_cast<std::size_t>(size));
    } catch (const std::bad_alloc&) {
    }
#else
    bytes.reserve(static_cast<std::size_t>(size));
#endif
}

}  // namespace

Status read_file(const std::string& path, std::vector<std::uint8_t>& bytes) {
    bytes.clear();
    if (path.empty()) return Status::error(StatusCode::io_error, "cannot open file: the path is empty");
    errno = 0;
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return Status::error(StatusCode::io_error, path + ": cannot open file (" + os_reason(errno) + ")");
    FileCloser closer{f};
    // Read in chunks rather than trusting a size from fseek/ftell: works for pipes and /proc too.
    // The size the file reports only reserves the room, once a first chunk could be read (a
    // directory opens but cannot be read, and reports a size that is none): the bytes then
    // land in one block instead of a doubling series of them, each copied into the next (a
    // 256 KiB PGM: 1.9 -> 1.2 ms to load in `ccm run`).
    long size_hint = -1;
    if (std::fseek(f, 0, SEEK_END) == 0) {
        size_hint = std::ftell(f);
        std::rewind(f);
    }
    std::uint8_t buffer[1 << 16];
    for (;;) {
        errno = 0;
        const std::size_t n = std::fread(buffer, 1, sizeof buffer, f);
        if (n > 0) {
            if (bytes.empty()) reserve_hint(bytes, size_hint);
            bytes.insert(bytes.end(), buffer, buffer + n);
        }
        if (n < sizeof buffer) {
            if (std::ferror(f)) {
                const int err = errno;
                bytes.clear();
                return Status::error(StatusCode::io_error, path + ": read error (" + os_reason(err) + ")");
            }
            break;  // end of file
        }
    }
    return Status::success();
}

Status write_file(const std::string& path, const void* data, std::size_t size) {
    if (size > 0 && data == nullptr)
        return Status::error(StatusCode::invalid_argument, path + ": nothing to write (null data)");
    detail::FileWriter file;
    Status st = file.open(path);
    if (st) st = file.append(data, size);
    if (st) st = file.commit();
    return st;
}

namespace detail {

FileWriter::~FileWriter() { discard(); }

void FileWriter::discard() {
    if (file_) {
        std::fclose(file_);
        file_ = nullptr;
        std::remove(tmp_.c_str());
    }
}

Status FileWriter::open(const std::string& path) {
    discard();
    if (path.empty()) return failure_ = Status::error(StatusCode::io_error, "cannot write file: the path is empty");
    path_ = path;
    tmp_ = path + ".tmp";
    errno = 0;
    file_ = std::fopen(tmp_.c_str(), "wb");
    if (!file_)
        return failure_ = Status::error(StatusCode::io_error, tmp_ + ": cannot create file (" + os_reason(errno) + ")");
    failure_ = Status::success();
    return failure_;
}

Status FileWriter::append(const void* data, std::size_t size) {
    if (!failure_ || size == 0) return failure_;
    if (!file_) return failure_ = Status::error(StatusCode::io_error, "cannot write file: it is not open");
    errno = 0;
    if (std::fwrite(data, 1, size, file_) != size) {
        failure_ = Status::error(StatusCode::io_error, tmp_ + ": write error (" + os_reason(errno) + ")");
        discard();
    }
    return failure_;
}

Status FileWriter::commit() {
    if (!failure_) return failure_;
    if (!file_) return failure_ = Status::error(StatusCode::io_error, "cannot write file: it is not open");
    errno = 0;
    const bool flushed = std::fflush(file_) == 0;
    int err = errno;
    const bool closed = std::fclose(file_) == 0;
    if (flushed && !closed) err = errno;
    file_ = nullptr;
    if (!flushed || !closed) {
        std::remove(tmp_.c_str());
        return failure_ = Status::error(StatusCode::io_error, tmp_ + ": write error (" + os_reason(err) + ")");
    }
    // Remove the old file first, so that the rename creates the name instead of replacing a
    // file: ext4 (mount option auto_da_alloc, the default) answers a rename over an existing
    // file by writing the new file's data out at once, which cost 3-7 ms a file, a fifth of a
    // small `ccm run` (docs/render-io.md#output-files). What a reader of `path` can see is
    // unchanged except for one instant: the old file, then no file between the removal and
    // the rename, then the complete new one; never a part-written file. (Durability after a
    // power loss was never promised: there is no fsync.) A removal that fails (no old file,
    // or one we may not remove) is left for rename to report; like std::remove, this also
    // takes away an empty directory of that name, which rename would have refused.
    std::remove(path_.c_str());
    errno = 0;
    if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
        err = errno;
        std::remove(tmp_.c_str());
        return failure_ = Status::error(StatusCode::io_error,
                                        path_ + ": cannot replace file with " + tmp_ + " (" + os_reason(err) + ")");
    }
    return failure_;
}

}  // namespace detail

}  // namespace ccm
