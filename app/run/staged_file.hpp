// An output file that is written under a temporary name beside its own and renamed to its name
// only once the run is known to go ahead: a run refused at its first decision then leaves nothing
// (docs/reliability.md). Standard output and files that are not regular (a FIFO, /dev/null) are
// written where they are: they cannot be renamed.
#pragma once

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <string>

namespace jamsim {

class StagedFile {
 public:
  StagedFile(std::string path, bool stage) : path_(std::move(path)), open_path_(path_) {
    struct stat st {};
    const bool special = path_ == "-" || (::stat(path_.c_str(), &st) == 0 && !S_ISREG(st.st_mode));
    if (!stage || special) return;
    const std::size_t slash = path_.rfind('/');
    const std::string dir = slash == std::string::npos ? "" : path_.substr(0, slash + 1);
    const std::string base = slash == std::string::npos ? path_ : path_.substr(slash + 1);
    open_path_ = dir + "." + base + "." + std::to_string(::getpid()) + ".jamsim-tmp";
    staged_ = true;
  }
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;
  ~StagedFile() { keep(); }

  // Where to open the file now.
  const std::string& open_path() const { return open_path_; }
  // Gives the file its name (an open stream keeps writing to it). False when the rename failed.
  bool keep() {
    if (!staged_) return true;
    staged_ = false;
    return std::rename(open_path_.c_str(), path_.c_str()) == 0;
  }
  // Removes what was written under the temporary name; a file written in place stays.
  void discard() {
    if (!staged_) return;
    staged_ = false;
    std::remove(open_path_.c_str());
  }
  bool staged() const { return staged_; }

 private:
  std::string path_;
  std::string open_path_;
  bool staged_ = false;
};

}  // namespace jamsim
