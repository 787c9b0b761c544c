// png_check: asserts properties of a screenshot written by `kosei --headless`, for ctest.
//
//   png_check IMAGE.png [--size WxH] [--min-colours N] [--region X,Y,W,H]
//                       [--colour RRGGBB:MIN_PIXELS]... [--differs OTHER.png:MIN_PIXELS]
//                       [--unchanged RRGGBB:OTHER.png:MAX_PIXELS]...
//
// --size        the image must be exactly W x H pixels
// --min-colours the whole image must contain at least N distinct RGB colours (not blank)
// --region      restricts --colour and --differs to this rectangle (default: the whole image),
//               e.g. the 3D view without the UI panels
// --colour      at least MIN_PIXELS pixels in the region have the chromaticity of the sRGB colour
//               RRGGBB (shading changes brightness, not hue) and are not dark
// --differs     at least MIN_PIXELS pixels in the region differ from OTHER.png by more than
//               24/255 in some channel (the scene changed between the two screenshots)
// --unchanged   at most MAX_PIXELS of the region's pixels that have the colour RRGGBB (as for
//               --colour) in this image or in OTHER.png differ between the two (as for
//               --differs): what is drawn in that colour did not move
// Prints one line per check; exits 0 when all pass, 1 when one fails, 2 on usage errors.
#include <stb/stb_image.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  const unsigned char* at(int x, int y) const {
    return rgba.data() +
           (static_cast<size_t>(y) * static_cast<size_t>(width) + static_cast<size_t>(x)) * 4;
  }
};

struct Region {
  int x = 0, y = 0, w = -1, h = -1;
};

bool load(const std::string& path, Image& out) {
  int channels = 0;
  std::unique_ptr<unsigned char, decltype(&stbi_image_free)> data(
      stbi_load(path.c_str(), &out.width, &out.height, &channels, 4), &stbi_image_free);
  if (!data) {
    std::fprintf(stderr, "png_check: cannot read %s: %s\n", path.c_str(), stbi_failure_reason());
    return false;
  }
  out.rgba.assign(data.get(), data.get() + static_cast<size_t>(out.width) * out.height * 4);
  return true;
}

bool fail(const std::string& message) {
  std::printf("FAIL %s\n", message.c_str());
  return false;
}

bool pass(const std::string& message) {
  std::printf("ok   %s\n", message.c_str());
  return true;
}

Region clamp_region(Region r, const Image& image) {
  if (r.w < 0) r.w = image.width;
  if (r.h < 0) r.h = image.height;
  r.x = std::max(0, std::min(r.x, image.width));
  r.y = std::max(0, std::min(r.y, image.height));
  r.w = std::min(r.w, image.width - r.x);
  r.h = std::min(r.h, image.height - r.y);
  return r;
}

bool check_size(const Image& image, int w, int h) {
  const std::string got = std::to_string(image.width) + "x" + std::to_string(image.height);
  if (image.width != w || image.height != h)
    return fail("size is " + got + ", expected " + std::to_string(w) + "x" + std::to_string(h));
  return pass("size " + got);
}

bool check_colours(const Image& image, long minimum) {
  std::set<unsigned> colours;
  for (size_t i = 0; i < image.rgba.size(); i += 4)
    colours.insert(image.rgba[i] | (image.rgba[i + 1] << 8) | (image.rgba[i + 2] << 16));
  const std::string what = std::to_string(colours.size()) + " distinct colours";
  if (static_cast<long>(colours.size()) < minimum)
    return fail(what + ", expected at least " + std::to_string(minimum));
  return pass(what);
}

// Pixels whose chromaticity (r, g, b) / (r + g + b) is within 0.035 of the target's and whose
// brightness is at least a third of the target's.
bool has_colour(const unsigned char* p, unsigned rgb) {
  const double tr = (rgb >> 16) & 255, tg = (rgb >> 8) & 255, tb = rgb & 255;
  const double tsum = tr + tg + tb;
  const double sum = p[0] + p[1] + p[2];
  if (sum < tsum / 3.0) return false;
  const double dr = p[0] / sum - tr / tsum, dg = p[1] / sum - tg / tsum,
               db = p[2] / sum - tb / tsum;
  return dr * dr + dg * dg + db * db < 0.035 * 0.035;
}

bool pixels_differ(const unsigned char* a, const unsigned char* b) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(a[c] - b[c]) > 24) return true;
  return false;
}

bool check_colour(const Image& image, const Region& r, unsigned rgb, long minimum) {
  long count = 0;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x) count += has_colour(image.at(x, y), rgb) ? 1 : 0;
  char name[16];
  std::snprintf(name, sizeof name, "%06x", rgb);
  const std::string what = std::to_string(count) + " pixels of colour " + name;
  if (count < minimum) return fail(what + ", expected at least " + std::to_string(minimum));
  return pass(what);
}

bool check_differs(const Image& image, const Region& r, const std::string& other_path,
                   long minimum) {
  Image other;
  if (!load(other_path, other)) return fail("cannot compare with " + other_path);
  if (other.width != image.width || other.height != image.height)
    return fail(other_path + " has a different size");
  long count = 0;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x) count += pixels_differ(image.at(x, y), other.at(x, y));
  const std::string what = std::to_string(count) + " pixels differ from " + other_path;
  if (count < minimum) return fail(what + ", expected at least " + std::to_string(minimum));
  return pass(what);
}

bool check_unchanged(const Image& image, const Region& r, unsigned rgb,
                     const std::string& other_path, long maximum) {
  Image other;
  if (!load(other_path, other)) return fail("cannot compare with " + other_path);
  if (other.width != image.width || other.height != image.height)
    return fail(other_path + " has a different size");
  long coloured = 0, changed = 0;
  for (int y = r.y; y < r.y + r.h; ++y) {
    for (int x = r.x; x < r.x + r.w; ++x) {
      const unsigned char* a = image.at(x, y);
      const unsigned char* b = other.at(x, y);
      if (!has_colour(a, rgb) && !has_colour(b, rgb)) continue;
      ++coloured;
      if (pixels_differ(a, b)) ++changed;
    }
  }
  char name[16];
  std::snprintf(name, sizeof name, "%06x", rgb);
  const std::string what = std::to_string(changed) + " of " + std::to_string(coloured) +
                           " pixels of colour " + name + " differ from " + other_path;
  if (changed > maximum) return fail(what + ", expected at most " + std::to_string(maximum));
  return pass(what);
}

int usage(const char* problem) {
  std::fprintf(stderr,
               "png_check: %s\nusage: png_check IMAGE.png [--size WxH] [--min-colours N] "
               "[--region X,Y,W,H] [--colour RRGGBB:MIN]... [--differs OTHER.png:MIN] "
               "[--unchanged RRGGBB:OTHER.png:MAX]...\n",
               problem);
  return 2;
}

// Splits "A:B" at the last colon.
bool split_colon(const std::string& s, std::string& a, long& b) {
  const size_t colon = s.rfind(':');
  if (colon == std::string::npos) return false;
  a = s.substr(0, colon);
  char* end = nullptr;
  b = std::strtol(s.c_str() + colon + 1, &end, 10);
  return end != s.c_str() + colon + 1 && *end == '\0';
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage("no image given");
  Image image;
  if (!load(argv[1], image)) return 1;
  Region region;
  bool ok = true;
  for (int i = 2; i < argc; ++i) {
    const std::string option = argv[i];
    if (i + 1 >= argc) return usage(("option " + option + " needs a value").c_str());
    const std::string value = argv[++i];
    if (option == "--size") {
      int w = 0, h = 0;
      if (std::sscanf(value.c_str(), "%dx%d", &w, &h) != 2) return usage("bad --size");
      ok = check_size(image, w, h) && ok;
    } else if (option == "--min-colours") {
      ok = check_colours(image, std::atol(value.c_str())) && ok;
    } else if (option == "--region") {
      if (std::sscanf(value.c_str(), "%d,%d,%d,%d", &region.x, &region.y, &region.w, &region.h) !=
          4)
        return usage("bad --region");
      region = clamp_region(region, image);
    } else if (option == "--colour") {
      std::string hex;
      long minimum = 0;
      if (!split_colon(value, hex, minimum) || hex.size() != 6) return usage("bad --colour");
      const auto rgb = static_cast<unsigned>(std::strtoul(hex.c_str(), nullptr, 16));
      ok = check_colour(image, clamp_region(region, image), rgb, minimum) && ok;
    } else if (option == "--differs") {
      std::string other;
      long minimum = 0;
      if (!split_colon(value, other, minimum)) return usage("bad --differs");
      ok = check_differs(image, clamp_region(region, image), other, minimum) && ok;
    } else if (option == "--unchanged") {
      std::string rest;
      long maximum = 0;
      if (value.size() < 8 || value[6] != ':' || !split_colon(value.substr(7), rest, maximum))
        return usage("bad --unchanged");
      const auto rgb = static_cast<unsigned>(std::strtoul(value.substr(0, 6).c_str(), nullptr, 16));
      ok = check_unchanged(image, clamp_region(region, image), rgb, rest, maximum) && ok;
    } else {
      return usage(("unknown option " + option).c_str());
    }
  }
  return ok ? 0 : 1;
}
