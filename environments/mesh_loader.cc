#include "environments/mesh_loader.h"

#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <sstream>

#include "algorithms/input_error.h"

namespace oabench {

MeshShape LoadMesh(const std::string& path, double scale, const SourceMark& where) {
  const auto fail = [&](const std::string& what) -> InputError {
    return InputError(ToString(where) + ": mesh '" + path + "': " + what);
  };
  Assimp::Importer importer;
  // Scenes are z-up and a mesh's coordinates are taken as written: without this, assimp turns
  // a z-up Collada file into its own y-up convention.
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Points and lines have no surface to collide with: drop them.
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType |
                // Bakes the node hierarchy's transforms into the vertices, so the meshes of a
                // file sit where the file puts them.
                aiProcess_PreTransformVertices);
  if (scene == nullptr) {
    throw fail(std::string("expected a mesh file assimp can read (.obj, .stl, .dae), got: ") +
               importer.GetErrorString());
  }
  MeshShape mesh;
  mesh.file = path;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    const int offset = static_cast<int>(mesh.vertices_B.size());
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      const aiVector3D& p = part->mVertices[v];
      const Eigen::Vector3d vertex_B(scale * p.x, scale * p.y, scale * p.z);
      // assimp reads "nan" and "1e999" as numbers; such a vertex would poison every distance
      // query (clearance 0 without a collision) instead of failing here.
      if (!vertex_B.allFinite()) {
        std::ostringstream where_it_is;
        where_it_is << "(" << p.x << ", " << p.y << ", " << p.z << ")";
        if (scale != 1.0) where_it_is << " times scale " << scale;
        throw fail("expected finite vertex coordinates, got a vertex at " + where_it_is.str());
      }
      mesh.vertices_B.push_back(vertex_B);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      mesh.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                  offset + static_cast<int>(face.mIndices[1]),
                                  offset + static_cast<int>(face.mIndices[2]));
    }
  }
  if (mesh.triangles.empty()) {
    throw fail("expected a mesh with at least one triangle, got " +
               std::to_string(scene->mNumMeshes) + " meshes and no triangles");
  }
  return mesh;
}

}  // namespace oabench
