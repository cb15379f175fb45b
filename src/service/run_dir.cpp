// The run directory: its creation and checks, the timeseries CSVs, the JSON files.

#include "run_dir.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "asvsim/service/service.hpp"

namespace asvsim::service {
namespace fs = std::filesystem;

namespace {
/// The run directory's path; `created` tells whether it was made here.
// the run directory as the endpoints name it: absolute, so a socket path in it
// means the same to every client (and to QLocalServer, which takes a relative
// name for an abstract server name, not a path)
std::string absolutePath(const std::string& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();  // "run/" -> "run"
  return p.string();
}

std::string prepareRunDir(const std::string& given, bool& created) {
  if (given.empty()) {
    const char* xdg = std::getenv("XDG_RUNTIME_DIR");
    std::string base = (xdg && *xdg && fs::is_directory(xdg)) ? xdg : "/tmp";
    std::string templ = base + "/asvsim-XXXXXX";
    if (!::mkdtemp(templ.data())) throw ServiceError("cannot create a run directory under " + base);
    created = true;
    return templ;  // mkdtemp creates it 0700
  }
  const std::string requested = absolutePath(given);  // "run/" and "run" are one directory
  struct stat st {};
  if (::stat(requested.c_str(), &st) != 0) {
    std::error_code ec;
    fs::create_directories(fs::path(requested).parent_path().empty() ? fs::path(".") : fs::path(requested).parent_path(),
                           ec);
    if (::mkdir(requested.c_str(), 0700) != 0)
      throw ServiceError("--run-dir " + requested + ": cannot create the directory");
    created = true;
    return requested;
  }
  if (!S_ISDIR(st.st_mode)) throw ServiceError("--run-dir " + requested + ": exists and is not a directory");
  if (st.st_uid != ::geteuid() || (st.st_mode & 022) != 0)
    throw ServiceError("--run-dir " + requested +
                       ": must be owned by you and not writable by group or others (the sockets live there)");
  return requested;
}
}  // namespace

RunDirectory::RunDirectory(const std::string& requested) {
  bool created = false;
  path_ = prepareRunDir(requested, created);
  created_ = created;
}

void RunDirectory::discard() {
  if (!csv_.empty()) return;
  // the files it wrote itself (the access token), then the directory if it made it:
  // rmdir, not remove_all, so a directory someone else put a file in stays
  for (const std::string& f : private_files_) ::unlink(f.c_str());
  private_files_.clear();
  if (created_) ::rmdir(path_.c_str());
}

std::string RunDirectory::file(const std::string& name) const { return (fs::path(path_) / name).string(); }

std::string RunDirectory::csvName(std::size_t v) const {
  return v == 0 ? "timeseries.csv" : "timeseries_" + std::to_string(v) + "_" + vessel_names_[v] + ".csv";
}

void RunDirectory::openTimeseries(const std::vector<std::string>& vessel_names, const std::vector<Sample>& first,
                                  unsigned sample_groups) {
  vessel_names_ = vessel_names;
  sample_groups_ = sample_groups;
  for (std::size_t v = 0; v < vessel_names_.size(); ++v) {
    csv_.push_back(std::make_unique<CsvTimeseriesWriter>(file(csvName(v)), MappedAppendFile::kDefaultChunkBytes,
                                                         sample_groups_));
    csv_.back()->write(first[v]);
  }
}

void RunDirectory::writeRows(const std::vector<Sample>& samples) {
  for (std::size_t v = 0; v < csv_.size(); ++v) csv_[v]->write(samples[v]);
}

void RunDirectory::rotateForReset(std::uint64_t reset, const std::vector<Sample>& first) {
  // the time series so far is kept beside the new one: timeseries.csv -> timeseries.reset-1.csv
  for (std::size_t v = 0; v < csv_.size(); ++v) {
    csv_[v].reset();
    const fs::path now = file(csvName(v));
    fs::path kept = now;
    kept.replace_extension(".reset-" + std::to_string(reset) + ".csv");
    std::error_code ec;
    fs::rename(now, kept, ec);
    csv_[v] = std::make_unique<CsvTimeseriesWriter>(now.string(), MappedAppendFile::kDefaultChunkBytes, sample_groups_);
    csv_[v]->write(first[v]);
  }
}

void RunDirectory::flush() {
  for (auto& w : csv_) w->flush();
}

void RunDirectory::writePrivateFile(const std::string& name, const std::string& text) {
  const std::string target = file(name);
  std::string temp = target + ".XXXXXX";
  // mkstemp creates the file mode 0600, so it is never readable by others, not even for a moment
  const int fd = ::mkostemp(temp.data(), O_CLOEXEC);
  if (fd < 0) throw ServiceError("cannot create " + target + ": " + std::strerror(errno));
  std::size_t off = 0;
  bool ok = true;
  while (ok && off < text.size()) {
    const ssize_t n = ::write(fd, text.data() + off, text.size() - off);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) off += static_cast<std::size_t>(n);
  }
  const int saved = errno;
  ok = ::close(fd) == 0 && ok;
  if (!ok || ::rename(temp.c_str(), target.c_str()) != 0) {
    const std::string why = std::strerror(ok ? errno : saved);
    ::unlink(temp.c_str());
    throw ServiceError("cannot write " + target + ": " + why);
  }
  private_files_.push_back(target);
}

void RunDirectory::writeJson(const std::string& name, const nlohmann::json& j) const {
  writeFileAtomically(file(name), j.dump(2) + "\n");
}

}  // namespace asvsim::service
