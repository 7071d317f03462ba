#include "scenes/gltf_io.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <span>
#include <string_view>
#include <utility>

#include "core/image_header.h"
#include "core/status.h"
#include "scenes/scene_limits.h"

namespace xs::scenes::gltf {

std::string OneLine(std::string_view text) {
  std::string out;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      if (!out.empty() && out.back() != ' ') out += "; ";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F) {
      static constexpr char kHex[] = "0123456789ABCDEF";
      const auto code = static_cast<unsigned char>(c);
      out += "\\x";
      out += kHex[code >> 4];
      out += kHex[code & 15];
    } else {
      out += c;
    }
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == ';')) out.pop_back();
  return out;
}

namespace {

namespace fs = std::filesystem;

std::string Str(uint64_t value) { return std::to_string(value); }
std::string Str(int value) { return std::to_string(value); }

std::vector<std::string> Lines(std::string_view text) {
  std::vector<std::string> lines;
  std::string line;
  for (char c : text) {
    if (c == '\n' || c == '\r') {
      if (!line.empty()) lines.push_back(line);
      line.clear();
    } else {
      line += c;
    }
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

// ---- Files --------------------------------------------------------------------------------------

// Reasons only; the caller names the file being loaded.
core::Expected<std::vector<uint8_t>> ReadFileBytes(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return core::MakeError("'" + path + "': no such file");
  if (!fs::is_regular_file(status)) return core::MakeError("'" + path + "': not a regular file");
  const uintmax_t size = fs::file_size(path, ec);
  if (ec) return core::MakeError("'" + path + "': " + ec.message());
  if (size > kMaxGltfFileBytes) {
    return core::MakeError("'" + path + "': " + Str(uint64_t{size}) + " bytes exceeds the limit of " +
                           Str(kMaxGltfFileBytes));
  }
  std::vector<uint8_t> bytes(static_cast<std::size_t>(size));
  std::ifstream in(path, std::ios::binary);
  if (!in) return core::MakeError("'" + path + "': cannot open");
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<uintmax_t>(in.gcount()) != size) return core::MakeError("'" + path + "': read failed");
  return bytes;
}

// tinygltf file-system callbacks: a size limit on everything read, no writing. tinygltf 2.7 percent-decodes
// a URI before asking (so Blender's "Base%20Color.png" works) but also turns '+' into a space (form encoding,
// not RFC 3986, where '+' is a literal plus), and tries the process's working directory after the glTF
// file's folder. So ExpandFilePath refuses any path outside the folder (returns "", which does not exist),
// and when the path as given names no file, tries it with every space put back as '+'. A path with a NUL
// (tinygltf decodes "%zz" as one) names no file.
struct FsContext {
  std::string base_prefix;  // the glTF file's folder with a trailing '/', as tinygltf's JoinPath writes it
};

bool IsRegularFile(const std::string& path) {
  std::error_code ec;
  return !path.empty() && path.find('\0') == std::string::npos && fs::is_regular_file(path, ec);
}

bool FsFileExists(const std::string& abs_filename, void*) { return IsRegularFile(abs_filename); }

std::string FsExpandFilePath(const std::string& path, void* user_data) {
  const auto& context = *static_cast<const FsContext*>(user_data);
  if (path.rfind(context.base_prefix, 0) != 0) return {};  // the working-directory fallback
  if (path.find('\0') != std::string::npos) return {};
  if (IsRegularFile(path)) return path;
  std::string plus = path;
  std::replace(plus.begin() + static_cast<std::ptrdiff_t>(context.base_prefix.size()), plus.end(), ' ', '+');
  return IsRegularFile(plus) ? plus : path;
}

bool FsReadWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  core::Expected<std::vector<uint8_t>> bytes = ReadFileBytes(path);
  if (!bytes) {
    if (err) *err += bytes.error().message + "\n";
    return false;
  }
  *out = std::move(bytes).value();
  return true;
}

bool FsWriteWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "writing is disabled\n";
  return false;
}

// Images: decoded by tinygltf's own stb loader (RGBA, 8 or 16 bits). Images stored in a bufferView are
// handed to the callback by tinygltf before that view is bounds-checked, so they are left alone here and
// decoded after validation; uri and data: images arrive as bytes tinygltf read itself.

void DecodeImage(tinygltf::Image* image, int image_index, int req_width, int req_height, const uint8_t* bytes,
                 std::size_t size, ImageFailures& failures) {
  std::string err;
  std::string warn;
  if (size == 0 || size > static_cast<std::size_t>(INT_MAX)) {
    failures.reasons[image_index] = size == 0 ? "no bytes" : "too large";
    return;
  }
  // The size from the header before stb allocates width x height x 4 (x 2 for 16 bits) bytes. The name only
  // picks OIIO's first reader; glTF allows PNG and JPEG.
  const bool png = size >= 4 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N' && bytes[3] == 'G';
  core::Expected<core::ImageHeader> header =
      core::ReadImageHeaderFromMemory(std::span<const uint8_t>(bytes, size), png ? "image.png" : "image.jpg");
  if (header) {
    if (std::string problem = core::ImageSizeLimitProblem(header->width, header->height); !problem.empty()) {
      failures.refused[image_index] = std::move(problem);
      return;
    }
  }
  if (!tinygltf::LoadImageData(image, image_index, &err, &warn, req_width, req_height, bytes,
                               static_cast<int>(size), nullptr)) {
    image->image.clear();
    image->width = image->height = 0;
    failures.reasons[image_index] = OneLine(err);
  }
}

bool LoadImageCallback(tinygltf::Image* image, const int image_index, std::string* err, std::string* warn,
                       int req_width, int req_height, const unsigned char* bytes, int size, void* user_data) {
  (void)err;
  (void)warn;
  if (image->bufferView >= 0) return true;  // decoded after its bufferView is validated
  DecodeImage(image, image_index, req_width, req_height, bytes, size < 0 ? 0 : static_cast<std::size_t>(size),
              *static_cast<ImageFailures*>(user_data));
  return true;
}

// ---- JSON and GLB framing -----------------------------------------------------------------------

core::Status CheckJsonDepth(std::string_view json) {
  int depth = 0;
  bool in_string = false;
  bool escaped = false;
  for (char c : json) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      if (++depth > kMaxJsonDepth) {
        return core::MakeError("JSON nested deeper than " + Str(kMaxJsonDepth) + " levels");
      }
    } else if (c == '}' || c == ']') {
      --depth;
    }
  }
  return core::OkStatus();
}

uint32_t ReadLe32(const uint8_t* p) {
  return uint32_t{p[0]} | (uint32_t{p[1]} << 8) | (uint32_t{p[2]} << 16) | (uint32_t{p[3]} << 24);
}

constexpr uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kGlbChunkJson = 0x4E4F534A;  // "JSON"

bool HasGlbMagic(std::span<const uint8_t> bytes) {
  return bytes.size() >= 4 && ReadLe32(bytes.data()) == kGlbMagic;
}

// glTF 2.0 spec section 4.4 "Binary glTF Layout": 12-byte header (magic, version 2, total length), then
// chunks of (length, type, payload). Returns the JSON chunk; tinygltf re-checks the rest.
core::Expected<std::string_view> CheckGlbFraming(std::span<const uint8_t> bytes) {
  if (bytes.size() < 12) {
    return core::MakeError("truncated .glb: " + Str(uint64_t{bytes.size()}) + " bytes, the header needs 12");
  }
  const uint32_t version = ReadLe32(bytes.data() + 4);
  const uint32_t length = ReadLe32(bytes.data() + 8);
  if (version != 2) {
    return core::MakeError("GLB container version " + Str(uint64_t{version}) + ", only 2 is supported");
  }
  if (length > bytes.size()) {
    return core::MakeError("truncated .glb: the header says " + Str(uint64_t{length}) +
                           " bytes, the file has " + Str(uint64_t{bytes.size()}));
  }
  if (length < 20) return core::MakeError("truncated .glb: no room for the JSON chunk header");
  const uint64_t json_length = ReadLe32(bytes.data() + 12);
  const uint32_t json_type = ReadLe32(bytes.data() + 16);
  if (json_type != kGlbChunkJson) return core::MakeError("the first GLB chunk is not JSON");
  if (20 + json_length > length) {
    return core::MakeError("truncated .glb: the JSON chunk of " + Str(json_length) +
                           " bytes runs past the end (" + Str(uint64_t{length}) + " bytes)");
  }
  uint64_t offset = 20 + json_length;
  while (offset < length) {  // every further chunk must fit too
    if (offset + 8 > length) {
      return core::MakeError("truncated .glb: chunk header at byte " + Str(offset) + " is cut off");
    }
    const uint64_t chunk_length = ReadLe32(bytes.data() + offset);
    if (offset + 8 + chunk_length > length) {
      return core::MakeError("truncated .glb: the chunk at byte " + Str(offset) + " (" + Str(chunk_length) +
                             " bytes) runs past the end");
    }
    offset += 8 + chunk_length;
  }
  return std::string_view(reinterpret_cast<const char*>(bytes.data() + 20),
                          static_cast<std::size_t>(json_length));
}

}  // namespace

core::Expected<ParsedGltf> ParseGltfFile(const std::string& path) {
  core::Expected<std::vector<uint8_t>> bytes = ReadFileBytes(path);
  if (!bytes) {
    // ReadFileBytes names the path itself; the caller adds it once, so keep only the reason.
    const std::string& message = bytes.error().message;
    const std::string prefix = "'" + path + "': ";
    return core::MakeError(message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message);
  }
  if (bytes->empty()) return core::MakeError("empty file");
  const bool binary = HasGlbMagic(*bytes);
  std::string_view json;
  if (binary) {
    core::Expected<std::string_view> json_chunk = CheckGlbFraming(*bytes);
    if (!json_chunk) return json_chunk.error();
    json = *json_chunk;
  } else {
    json = std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  }
  if (core::Status s = CheckJsonDepth(json); !s) return s.error();

  tinygltf::TinyGLTF gltf;
  tinygltf::FsCallbacks callbacks{};
  callbacks.FileExists = &FsFileExists;
  callbacks.ExpandFilePath = &FsExpandFilePath;
  callbacks.ReadWholeFile = &FsReadWholeFile;
  callbacks.WriteWholeFile = &FsWriteWholeFile;
  std::string base_dir = fs::path(path).parent_path().string();
  if (base_dir.empty()) base_dir = ".";
  FsContext context{base_dir.back() == '/' ? base_dir : base_dir + "/"};
  callbacks.user_data = &context;
  gltf.SetFsCallbacks(callbacks);
  ParsedGltf parsed;
  gltf.SetImageLoader(&LoadImageCallback, &parsed.image_failures);
  tinygltf::Model& model = parsed.model;
  std::string err;
  std::string warn;
  bool ok = false;
  if (binary) {
    const auto length = static_cast<unsigned int>(ReadLe32(bytes->data() + 8));
    ok = gltf.LoadBinaryFromMemory(&model, &err, &warn, bytes->data(), length, base_dir);
  } else {
    ok = gltf.LoadASCIIFromString(&model, &err, &warn, json.data(), static_cast<unsigned int>(json.size()),
                                  base_dir);
  }
  if (!ok) {
    const std::string reason = OneLine(err);
    return core::MakeError(reason.empty() ? "tinygltf failed without a message" : "tinygltf: " + reason);
  }

  // tinygltf reports a missing external image with two lines of its own; the loader's one line per image
  // that was not decoded says it already (and a missing buffer is an error, never a warning).
  for (const std::string& line : Lines(warn)) {
    if (line.rfind("File not found : ", 0) == 0 ||
        line.rfind("Failed to load external 'uri' for image[", 0) == 0) {
      continue;
    }
    parsed.warnings.push_back("tinygltf: " + line);
  }

  // Images stored in bufferViews, now that the views can be checked.
  for (std::size_t i = 0; i < model.images.size(); ++i) {
    tinygltf::Image& image = model.images[i];
    if (image.bufferView < 0 || !image.image.empty()) continue;
    const int bv = image.bufferView;
    if (static_cast<std::size_t>(bv) >= model.bufferViews.size()) {
      return core::MakeError("image " + Str(uint64_t{i}) + ": bufferView " + Str(bv) + " out of range");
    }
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(bv)];
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
      return core::MakeError("image " + Str(uint64_t{i}) + ": bufferView " + Str(bv) +
                             " names a missing buffer");
    }
    const std::vector<unsigned char>& data = model.buffers[static_cast<std::size_t>(view.buffer)].data;
    if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
      return core::MakeError("image " + Str(uint64_t{i}) + ": bufferView " + Str(bv) + " exceeds its buffer");
    }
    DecodeImage(&image, static_cast<int>(i), image.width, image.height, data.data() + view.byteOffset,
                view.byteLength, parsed.image_failures);
  }
  return parsed;
}

}  // namespace xs::scenes::gltf
