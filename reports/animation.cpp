// Crack progression as an animated GIF written in-process with giflib: the springs panel of the frames.
#include <fcntl.h>
#include <gif_lib.h>
#include <unistd.h>

#include <cairo.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <unordered_map>

#include "reports/report_parts.hpp"

namespace mdem::reports {

namespace {

// One palette for every frame: the panel's own colours exactly (so a red crack stays #d62728),
// then a 6×6×6 cube for anti-aliased edges. 216 + 15 < 256 entries.
class Palette {
 public:
  Palette() {
    for (int r = 0; r < 6; ++r)
      for (int g = 0; g < 6; ++g)
        for (int b = 0; b < 6; ++b) add({static_cast<uint8_t>(51 * r), static_cast<uint8_t>(51 * g), static_cast<uint8_t>(51 * b)});
    for (Rgb c : {intact_colour, tension_colour, shear_colour, support_colour, Rgb{200, 200, 200}, Rgb{150, 0, 150}})
      exact_[key(c)] = add(c);
    for (std::size_t d = 0; d < 10; ++d) exact_[key(division_colour(d))] = add(division_colour(d));
    while (colours_.size() < 256) colours_.push_back({255, 255, 255});
  }
  GifByteType index(uint8_t r, uint8_t g, uint8_t b) const {
    const auto it = exact_.find(key({r, g, b}));
    if (it != exact_.end()) return it->second;
    auto q = [](uint8_t v) { return (v + 25) / 51; };
    return static_cast<GifByteType>(36 * q(r) + 6 * q(g) + q(b));
  }
  const std::vector<GifColorType>& colours() const { return colours_; }

 private:
  static uint32_t key(Rgb c) { return (uint32_t{c.r} << 16) | (uint32_t{c.g} << 8) | c.b; }
  GifByteType add(Rgb c) {
    colours_.push_back({c.r, c.g, c.b});
    return static_cast<GifByteType>(colours_.size() - 1);
  }
  std::vector<GifColorType> colours_;
  std::unordered_map<uint32_t, GifByteType> exact_;
};

// Writes the GIF; returns an empty string or why it failed.
std::string write_gif(const std::string& path, const RunFile& run, const View& view) {
  const std::size_t F = run.frame_count();
  const std::size_t count = std::min<std::size_t>(F, 200);
  const double M = static_cast<double>(run.bond_count());
  const Palette palette;
  int err = 0;
  // Opened here, not by EGifOpenFileName (which creates files 0600), so the GIF gets the
  // umask's permissions like every other figure.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0666);
  if (fd < 0) return std::string("cannot create ") + path;
  GifFileType* gif = EGifOpenFileHandle(fd, &err);  // owns fd from here
  if (!gif) {
    ::close(fd);
    return GifErrorString(err);
  }
  auto fail = [&](const char* what) {
    const std::string why = std::string(what) + ": " + (GifErrorString(gif->Error) ? GifErrorString(gif->Error) : "?");
    EGifCloseFile(gif, &err);
    return why;
  };
  ColorMapObject* map = GifMakeMapObject(256, palette.colours().data());
  EGifSetGifVersion(gif, true);
  const int screen = EGifPutScreenDesc(gif, view.width, view.height, 8, 0, map);
  GifFreeMapObject(map);
  if (screen == GIF_ERROR) return fail("screen descriptor");
  // Loop forever (the NETSCAPE2.0 application extension).
  const unsigned char loop[] = {1, 0, 0};
  if (EGifPutExtensionLeader(gif, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
      EGifPutExtensionBlock(gif, 11, "NETSCAPE2.0") == GIF_ERROR || EGifPutExtensionBlock(gif, 3, loop) == GIF_ERROR ||
      EGifPutExtensionTrailer(gif) == GIF_ERROR)
    return fail("loop extension");

  cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, view.width, view.height);
  std::vector<GifByteType> line(static_cast<std::size_t>(view.width));
  PanelScales none;
  std::string why;
  for (std::size_t k = 0; k < count && why.empty(); ++k) {
    const std::size_t f = count > 1 ? k * (F - 1) / (count - 1) : 0;
    const FrameData d = load_frame(run, f, false);
    std::size_t broken = 0;
    for (uint8_t s : d.bond_state) broken += s != 0;
    char caption[128];
    std::snprintf(caption, sizeof caption, "t = %.4g s   broken %zu (%.3g %%)", d.time, broken, M > 0 ? 100 * broken / M : 0.0);
    cairo_t* cr = cairo_create(surface);
    draw_panel(cr, run, d, Panel::springs, view, none, caption);
    cairo_destroy(cr);
    cairo_surface_flush(surface);

    GraphicsControlBlock gcb{DISPOSAL_UNSPECIFIED, false, 10, NO_TRANSPARENT_COLOR};  // 10 frames/s
    GifByteType ext[4];
    EGifGCBToExtension(&gcb, ext);
    if (EGifPutExtension(gif, GRAPHICS_EXT_FUNC_CODE, 4, ext) == GIF_ERROR ||
        EGifPutImageDesc(gif, 0, 0, view.width, view.height, false, nullptr) == GIF_ERROR) {
      why = "frame header";
      break;
    }
    const unsigned char* data = cairo_image_surface_get_data(surface);
    const int stride = cairo_image_surface_get_stride(surface);
    for (int y = 0; y < view.height; ++y) {
      const auto* row = reinterpret_cast<const uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
      for (int x = 0; x < view.width; ++x)
        line[static_cast<std::size_t>(x)] = palette.index((row[x] >> 16) & 0xff, (row[x] >> 8) & 0xff, row[x] & 0xff);
      if (EGifPutLine(gif, line.data(), view.width) == GIF_ERROR) {
        why = "image data";
        break;
      }
    }
  }
  cairo_surface_destroy(surface);
  if (!why.empty()) return fail(why.c_str());
  if (EGifCloseFile(gif, &err) == GIF_ERROR) return std::string("closing: ") + GifErrorString(err);
  return {};
}

}  // namespace

std::string make_animation(const RunFile& run, const View& view, const std::string& figdir, const std::string& prefix,
                           std::string& note) {
  if (run.frame_count() < 2) {
    note = "Animation skipped: fewer than two frames.";
    return {};
  }
  namespace fs = std::filesystem;
  const std::string gif = prefix + "cracks.gif";
  const fs::path target = fs::path(figdir) / gif;
  const fs::path partial = target.string() + ".partial";
  const std::string why = write_gif(partial.string(), run, view);
  std::error_code ec;
  if (why.empty()) fs::rename(partial, target, ec);
  if (!why.empty() || ec) {
    fs::remove(partial, ec);
    note = "Animation skipped: the GIF could not be written (" + (why.empty() ? ec.message() : why) + ").";
    return {};
  }
  note.clear();
  return gif;
}

}  // namespace mdem::reports
