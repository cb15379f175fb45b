#pragma once
/// \file
/// A crash-safe append-only file without a system call per record: the file
/// is memory-mapped (MAP_SHARED) a chunk at a time and records are copied
/// into the mapping. The mapped pages are the kernel's page cache, so a record
/// copied in is in the file even if the process is killed (SIGKILL) or crashes
/// the next instant; only a crash of the machine itself can lose it.
///
/// The file grows a chunk at a time (zero bytes past the last record) and is
/// cut to its exact length by flush(), close() and the destructor. A file left
/// by a killed process therefore ends in zero bytes after its last record, and
/// possibly a record cut short before them: readers keep completeLines() of it.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace asvsim {

/// The complete lines of a file written by MappedAppendFile (or any text
/// file): the text up to and including its last '\n' before the first zero
/// byte. A killed writer leaves zero padding and perhaps a cut-short last
/// line; both are cut.
std::string_view completeLines(std::string_view text);

/// Cuts the file at `path` to its completeLines() in place (a file left by a
/// killed run); returns the new length. Throws std::runtime_error naming the path.
std::uint64_t repairLinesFile(const std::string& path);

class MappedAppendFile {
 public:
  /// 4 MiB: ~20,000 rows of a time series per growth (an hour at 20 Hz is
  /// 14 MB: 4 growths); smaller chunks cost more system time per byte.
  static constexpr std::size_t kDefaultChunkBytes = std::size_t{4} << 20;

  /// Creates (truncates) `path`; `chunk_bytes` is rounded up to whole pages.
  /// Throws std::runtime_error naming the path.
  explicit MappedAppendFile(const std::string& path, std::size_t chunk_bytes = kDefaultChunkBytes);
  /// Closes the file at its exact length; errors are swallowed (call close() to see them).
  ~MappedAppendFile();
  MappedAppendFile(const MappedAppendFile&) = delete;
  MappedAppendFile& operator=(const MappedAppendFile&) = delete;

  /// Appends one record (e.g. a line with its '\n'). When it returns, the
  /// record is in the file as far as a kill of this process goes. It becomes
  /// part of the length close() keeps only once it is whole: a record that an
  /// error (disk full) cuts short is dropped at close. Throws std::runtime_error
  /// naming the path when the file cannot grow.
  void append(std::string_view record);
  /// Cuts the file to the records so far (no zero padding): a plain reader
  /// sees exactly them. The next append grows the file again.
  void flush();
  /// flush() and close the file; later appends throw. Idempotent.
  void close();

  /// Bytes of whole records written so far (the length the file closes to).
  std::uint64_t size() const { return committed_; }
  const std::string& path() const { return path_; }

 private:
  void grow(std::uint64_t at);
  void unmap();
  void cutToCommitted();

  std::string path_;
  int fd_ = -1;
  std::size_t chunk_bytes_ = 0;
  std::size_t page_bytes_ = 0;
  char* map_ = nullptr;             ///< the window [map_offset_, map_offset_ + map_bytes_) of the file
  std::uint64_t map_offset_ = 0;
  std::size_t map_bytes_ = 0;
  std::uint64_t file_bytes_ = 0;    ///< the file's length now (records and padding)
  std::uint64_t committed_ = 0;     ///< end of the last whole record
};

}  // namespace asvsim
