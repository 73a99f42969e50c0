// The assimp module (format_modules.hpp): assimp's importer, run in the mesh reader's child process.  Only this
// file links assimp, so that programs load it when they first read a mesh file, not at start.
#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/MemoryIOWrapper.h>
#include <assimp/cimport.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <string>

#include "../format_modules.hpp"
#include "hsig/io/detail/fd_io.hpp"

namespace hsig::io::detail {

namespace {

// assimp repairs some corruption with no more than a log line (an OBJ or OFF face index past the vertices is
// clamped to the last vertex): the child listens to the log and refuses a file whose import logged an error.
std::string first_import_error;
void on_assimp_log(const char* message, char*) {
  if (first_import_error.empty() && std::strncmp(message, "Error", 5) == 0) {
    std::string m = message;
    if (const auto colon = m.find(": "); colon != std::string::npos) m = m.substr(colon + 2);
    while (!m.empty() && (m.back() == '\n' || m.back() == '\r')) m.pop_back();
    first_import_error = m.substr(0, 512);
  }
}

// The files assimp may open: the mesh itself from the bytes the parent read (so that a FIFO or a process
// substitution is read once, by the parent), and side files (an OBJ's mtllib, a glTF's buffers and images) only
// when they are regular files — a FIFO or a device named by a model would block the import or read without end.
class MeshFiles : public Assimp::DefaultIOSystem {
 public:
  MeshFiles(const char* path, const std::string& bytes) : path_(path), bytes_(bytes) {}
  bool Exists(const char* file) const override { return file == path_ || regular(file); }
  Assimp::IOStream* Open(const char* file, const char* mode) override {
    if (file == path_)
      return new Assimp::MemoryIOStream(reinterpret_cast<const std::uint8_t*>(bytes_.data()), bytes_.size());
    if (!regular(file)) {
      struct stat st {};
      if (::stat(file, &st) == 0 && refused.empty()) refused = file;
      return nullptr;
    }
    return Assimp::DefaultIOSystem::Open(file, mode);
  }
  std::string refused;  ///< the first side file that exists but was not opened, for the message

 private:
  static bool regular(const char* file) {
    struct stat st {};
    return ::stat(file, &st) == 0 && S_ISREG(st.st_mode);
  }
  std::string path_;
  const std::string& bytes_;
};

// The child (detail::run_in_child): import, then send status, counts, coordinates and indices down the pipe.
void import_in_child(const char* path, const std::string& bytes, int fd, std::size_t memory_limit_bytes) {
  const unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_PreTransformVertices |
                         aiProcess_SortByPType | aiProcess_ValidateDataStructure;
  aiLogStream log{on_assimp_log, nullptr};
  aiAttachLogStream(&log);
  Assimp::Importer importer;
  auto* files = new MeshFiles(path, bytes);
  importer.SetIOHandler(files);  // the importer owns it
  const aiScene* scene = importer.ReadFile(path, flags);
  auto fail = [&](std::string why) {
    if (!files->refused.empty())
      why += " (" + files->refused + " is not a regular file: side files are read only when they are)";
    // In hsig's words: assimp passes the C++ library's own texts through (an AMF index past its array surfaces as
    // "vector::_M_range_check ..."), and a reason longer than the parent reads would be lost whole.
    if (why.find("_M_range_check") != std::string::npos || why.find("out_of_range") != std::string::npos)
      why = "an index in the file is out of range (the file is malformed)";
    if (why.size() > 1000) why = why.substr(0, 1000) + " ...";
    const std::uint8_t status = 1;
    const std::uint64_t n = why.size();
    write_all(fd, &status, 1);
    write_all(fd, &n, 8);
    write_all(fd, why.data(), why.size());
    ::_exit(0);  // the child ends here (the parent reads the reason)
  };
  if (!scene) {
    const std::string why = importer.GetErrorString();
    if (why.find("bad_alloc") != std::string::npos)
      fail("the importer ran out of its memory limit (" + std::to_string(memory_limit_bytes >> 20) +
           " MiB): the file declares more than it holds, or is too large");
    fail("not a readable mesh (" + why + ")");
  }
  if (!first_import_error.empty()) fail("the importer found an error in the file: " + first_import_error);
  std::uint64_t nv = 0, nf = 0, other = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    nv += mesh->mNumVertices;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) (mesh->mFaces[f].mNumIndices == 3 ? nf : other) += 1;
  }
  if (nv > kMaxMeshVertices || nf > kMaxMeshFaces) fail("more than 2^28 vertices or faces");
  const std::uint8_t ok = 0;
  write_all(fd, &ok, 1);
  write_all(fd, &nv, 8);
  write_all(fd, &nf, 8);
  write_all(fd, &other, 8);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const double xyz[3] = {mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z};
      write_all(fd, xyz, sizeof xyz);
    }
  }
  std::uint64_t base = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      std::uint64_t idx[3];
      for (int i = 0; i < 3; ++i) idx[i] = base + face.mIndices[i];
      write_all(fd, idx, sizeof idx);
    }
    base += mesh->mNumVertices;
  }
}

bool extension_supported(const char* extension) { return aiIsExtensionSupported(extension) == AI_TRUE; }

}  // namespace

}  // namespace hsig::io::detail

extern "C" __attribute__((visibility("default"))) const void* hsig_io_assimp_module() {
  static const hsig::io::detail::MeshModule table{
      hsig::io::detail::kFormatModuleAbi, hsig::io::detail::extension_supported, hsig::io::detail::import_in_child};
  return &table;
}
