#include "brdf/verilated_block.h"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <utility>

#include "svdpi.h"

namespace brdf::verilated {
namespace {

// What the model being built on this thread is to read. Thread-local: the
// benches build models on several threads at once, each with its own image.
thread_local const std::string* t_offered_image = nullptr;
thread_local std::function<std::string(const char*)> t_choose;  // empty: t_offered_image
thread_local std::string t_chosen;
thread_local bool t_image_asked = false;

}  // namespace

// The one definition of the RTL's DPI import (rtl/brdf_prom.v), shared by
// every Verilated class of the executable.
extern "C" const char* brdf_prom_image_file() {
  t_image_asked = true;
  if (t_choose) {
    const char* scope = svGetNameFromScope(svGetScope());
    t_chosen = t_choose(scope != nullptr ? scope : "");
    return t_chosen.c_str();
  }
  return t_offered_image != nullptr ? t_offered_image->c_str() : "";
}

namespace detail {

ImageOffer::ImageOffer(const std::string& image) {
  t_offered_image = &image;
  t_image_asked = false;
}

ImageOffer::ImageOffer(std::function<std::string(const char* scope)> choose) {
  t_choose = std::move(choose);
  t_image_asked = false;
}

ImageOffer::~ImageOffer() {
  t_offered_image = nullptr;
  t_choose = nullptr;
  t_image_asked = false;
}

bool ImageOffer::asked() const { return t_image_asked; }

}  // namespace detail

// The words as a $readmemh image in a pipe, read through /proc/self/fd:
// nothing on disk, so nothing to clean up and no write to fail on a full
// disk. Written whole and closed before the model reads it, so the pipe must
// hold it all: one word is at most 9 bytes, 1024 words fit the default
// 64 KiB, and a larger image asks for a larger pipe.
class PromImage::Pipe {
 public:
  explicit Pipe(const std::string& text) {
    int fds[2];
    if (pipe2(fds, O_CLOEXEC | O_NONBLOCK) != 0)
      throw std::runtime_error("PROM image: cannot create a pipe");
    read_fd_ = fds[0];
    if (fcntl(fds[1], F_GETPIPE_SZ) < static_cast<int>(text.size()))
      fcntl(fds[1], F_SETPIPE_SZ, static_cast<int>(text.size()));
    const ssize_t written = write(fds[1], text.data(), text.size());
    close(fds[1]);
    if (written != static_cast<ssize_t>(text.size())) {
      close(read_fd_);
      throw std::runtime_error("PROM image: " + std::to_string(text.size()) +
                               " bytes do not fit a pipe");
    }
    path_ = "/proc/self/fd/" + std::to_string(read_fd_);
  }
  ~Pipe() { close(read_fd_); }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  const std::string& path() const { return path_; }

 private:
  int read_fd_ = -1;
  std::string path_;
};

PromImage PromImage::of_file(std::string checked_path) {
  PromImage image;
  image.path_ = std::move(checked_path);
  return image;
}

PromImage PromImage::of_words(std::vector<uint32_t> words, std::optional<PromFault> fault) {
  if (fault) words.at(static_cast<size_t>(fault->address)) ^= 1u << fault->bit;
  std::string text;
  char line[16];
  for (const uint32_t w : words) text.append(line, std::snprintf(line, sizeof line, "%x\n", w));
  return of_text(text);
}

PromImage PromImage::of_text(const std::string& hex_text) {
  PromImage image;
  image.pipe_ = std::make_shared<Pipe>(hex_text);
  image.path_ = image.pipe_->path();
  return image;
}

}  // namespace brdf::verilated
