#include "asvsim/io/mapped_file.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

namespace asvsim {
namespace {

std::runtime_error ioError(const std::string& path, const std::string& what, int err) {
  return std::runtime_error(path + ": " + what + ": " + std::strerror(err));
}

// reserves [from, to) of the file on disk and sets its length to `to`: a full
// disk fails here, with an error, and not later as a SIGBUS on a mapped page
int extendFile(int fd, std::uint64_t from, std::uint64_t to) {
#ifdef __linux__
  if (::fallocate(fd, 0, static_cast<off_t>(from), static_cast<off_t>(to - from)) == 0) return 0;
  // a file system without fallocate: a sparse extension (the blocks are found when written)
  if (errno != EOPNOTSUPP && errno != ENOSYS) return errno;
#else
  (void)from;
#endif
  return ::ftruncate(fd, static_cast<off_t>(to)) == 0 ? 0 : errno;
}

}  // namespace

std::string_view completeLines(std::string_view text) {
  const std::size_t zero = text.find('\0');
  if (zero != std::string_view::npos) text = text.substr(0, zero);
  const std::size_t nl = text.rfind('\n');
  return nl == std::string_view::npos ? std::string_view{} : text.substr(0, nl + 1);
}

std::uint64_t repairLinesFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ioError(path, "cannot read", errno);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t keep = completeLines(text).size();
  if (keep != text.size() && ::truncate(path.c_str(), static_cast<off_t>(keep)) != 0) throw ioError(path, "cannot cut", errno);
  return keep;
}

MappedAppendFile::MappedAppendFile(const std::string& path, std::size_t chunk_bytes) : path_(path) {
  page_bytes_ = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  chunk_bytes_ = std::max(page_bytes_, (chunk_bytes + page_bytes_ - 1) / page_bytes_ * page_bytes_);
  // read and write: a shared writable mapping needs both
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw ioError(path, "cannot create", errno);
}

MappedAppendFile::~MappedAppendFile() {
  try {
    close();
  } catch (const std::exception&) {
    // a destructor does not throw; the records are in the file all the same
  }
}

void MappedAppendFile::append(std::string_view record) {
  if (fd_ < 0) throw std::runtime_error(path_ + ": cannot write: the file is closed");
  std::uint64_t at = committed_;
  while (!record.empty()) {
    if (at >= map_offset_ + map_bytes_ || map_ == nullptr) grow(at);
    const std::size_t room = static_cast<std::size_t>(map_offset_ + map_bytes_ - at);
    const std::size_t n = std::min(room, record.size());
    std::memcpy(map_ + (at - map_offset_), record.data(), n);
    at += n;
    record.remove_prefix(n);
  }
  committed_ = at;
}

void MappedAppendFile::grow(std::uint64_t at) {
  unmap();
  // the window starts at the page holding `at`, so it always has room after `at`
  const std::uint64_t offset = at / page_bytes_ * page_bytes_;
  const std::uint64_t end = offset + chunk_bytes_;
  if (end > file_bytes_) {
    if (const int err = extendFile(fd_, file_bytes_, end)) throw ioError(path_, "cannot grow the file", err);
    file_bytes_ = end;
  }
  void* p = ::mmap(nullptr, chunk_bytes_, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, static_cast<off_t>(offset));
  if (p == MAP_FAILED) throw ioError(path_, "cannot map the file", errno);
#ifdef MADV_POPULATE_WRITE
  // fault the whole window in with one call instead of one trap per page (best effort)
  (void)::madvise(p, chunk_bytes_, MADV_POPULATE_WRITE);
#endif
  map_ = static_cast<char*>(p);
  map_offset_ = offset;
  map_bytes_ = chunk_bytes_;
}

void MappedAppendFile::unmap() {
  if (map_ != nullptr) ::munmap(map_, map_bytes_);
  map_ = nullptr;
  map_bytes_ = 0;
}

void MappedAppendFile::cutToCommitted() {
  unmap();
  if (file_bytes_ == committed_) return;
  if (::ftruncate(fd_, static_cast<off_t>(committed_)) != 0) throw ioError(path_, "cannot cut the file to its length", errno);
  file_bytes_ = committed_;
}

void MappedAppendFile::flush() {
  if (fd_ < 0) return;
  cutToCommitted();
}

void MappedAppendFile::close() {
  if (fd_ < 0) return;
  const int fd = fd_;
  try {
    cutToCommitted();
  } catch (...) {
    ::close(fd);
    fd_ = -1;
    throw;
  }
  fd_ = -1;
  if (::close(fd) != 0) throw ioError(path_, "cannot close", errno);
}

}  // namespace asvsim
