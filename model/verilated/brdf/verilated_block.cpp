#include "brdf/verilated_block.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "brdf/temp_files.h"

namespace brdf::verilated {
namespace {

// What the model being built on this thread is to read. Thread-local: the
// benches build models on several threads at once, each with its own image.
thread_local const std::string* t_offered_image = nullptr;
thread_local bool t_image_asked = false;

}  // namespace

// The one definition of the RTL's DPI import (rtl/brdf_prom.v), shared by
// every Verilated class of the executable.
extern "C" const char* brdf_prom_image_file() {
  t_image_asked = true;
  return t_offered_image != nullptr ? t_offered_image->c_str() : "";
}

namespace detail {

ImageOffer::ImageOffer(const std::string& image) {
  t_offered_image = &image;
  t_image_asked = false;
}

ImageOffer::~ImageOffer() {
  t_offered_image = nullptr;
  t_image_asked = false;
}

bool ImageOffer::asked() const { return t_image_asked; }

}  // namespace detail

// A $readmemh file of the words, removed with the last PromImage that holds
// it (and on an interrupt, through brdf::temp_files).
class PromImage::TempFile {
 public:
  explicit TempFile(const std::vector<uint32_t>& words) {
    std::string name = (std::filesystem::temp_directory_path() / "brdf-prom-XXXXXX.hex").string();
    const int fd = mkstemps(name.data(), 4);
    if (fd < 0) throw std::runtime_error(name + ": cannot create the PROM image");
    path_ = name;
    temp_files::add(path_);
    FILE* out = fdopen(fd, "w");
    if (out == nullptr) close(fd);
    bool ok = out != nullptr;
    for (size_t a = 0; ok && a < words.size(); ++a) ok = std::fprintf(out, "%x\n", words[a]) > 0;
    if (out != nullptr) ok = std::fclose(out) == 0 && ok;
    if (!ok) {
      remove_file();
      throw std::runtime_error(name + ": cannot write the PROM image");
    }
  }
  ~TempFile() { remove_file(); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  void remove_file() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
    temp_files::remove(path_);
  }
  std::string path_;
};

PromImage PromImage::of_file(std::string checked_path) {
  PromImage image;
  image.path_ = std::move(checked_path);
  return image;
}

PromImage PromImage::of_words(std::vector<uint32_t> words, std::optional<PromFault> fault) {
  if (fault) words.at(static_cast<size_t>(fault->address)) ^= 1u << fault->bit;
  PromImage image;
  image.temp_ = std::make_shared<TempFile>(words);
  image.path_ = image.temp_->path();
  return image;
}

}  // namespace brdf::verilated
