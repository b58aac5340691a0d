// SPDX-License-Identifier: GPL-3.0-or-later
#include "assimp_writer.hpp"

#include <assimp/Exporter.hpp>
#include <assimp/GltfMaterial.h>
#include <assimp/IOStream.hpp>
#include <assimp/IOSystem.hpp>
#include <assimp/material.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cstring>
#include <deque>
#include <iterator>
#include <memory>

namespace libfloor {
namespace {

// A file assimp writes into; its bytes stay in the capture map after assimp closes it.
class CapturedStream : public Assimp::IOStream {
public:
    explicit CapturedStream(std::string& bytes) : m_bytes(bytes) {}

    size_t Read(void*, size_t, size_t) override { return 0; }

    size_t Write(const void* buffer, size_t size, size_t count) override {
        const std::size_t total = size * count;
        if (m_position + total > m_bytes.size()) m_bytes.resize(m_position + total);
        std::memcpy(m_bytes.data() + m_position, buffer, total);
        m_position += total;
        return count;
    }

    // Like a real file, seeking past the end is allowed (the glb writer skips its header and
    // comes back for it); the gap reads as zeros once something is written after it.
    aiReturn Seek(size_t offset, aiOrigin origin) override {
        std::size_t target = offset;
        if (origin == aiOrigin_CUR) target = m_position + offset;
        if (origin == aiOrigin_END) target = m_bytes.size() + offset;
        m_position = target;
        return aiReturn_SUCCESS;
    }

    size_t Tell() const override { return m_position; }
    size_t FileSize() const override { return m_bytes.size(); }
    void Flush() override {}

private:
    std::string& m_bytes;
    std::size_t m_position = 0;
};

// Write-only file system: every file opened for writing becomes an entry of `files`, in the
// order assimp opens them (a deque, so that open streams keep their bytes in place).
class CaptureIoSystem : public Assimp::IOSystem {
public:
    explicit CaptureIoSystem(std::deque<WrittenFile>& files) : m_files(files) {}

    bool Exists(const char* path) const override {
        return std::any_of(m_files.begin(), m_files.end(),
                           [&](const WrittenFile& file) { return file.path == path; });
    }

    char getOsSeparator() const override { return '/'; }

    Assimp::IOStream* Open(const char* path, const char* mode) override {
        if (!mode || (std::strchr(mode, 'w') == nullptr && std::strchr(mode, 'a') == nullptr))
            return nullptr;  // exporters never need to read
        for (WrittenFile& file : m_files) {
            if (file.path == path) {
                file.bytes.clear();
                return new CapturedStream(file.bytes);
            }
        }
        m_files.push_back({path, {}});
        return new CapturedStream(m_files.back().bytes);
    }

    void Close(Assimp::IOStream* stream) override { delete stream; }

private:
    std::deque<WrittenFile>& m_files;
};

aiMaterial* toAssimpMaterial(const ExportMaterial& material) {
    auto* out = new aiMaterial();
    const aiString name(material.name);
    out->AddProperty(&name, AI_MATKEY_NAME);
    // Alpha stays 1 here: the glTF exporter multiplies it by the opacity set below.
    const aiColor4D base(static_cast<ai_real>(material.linear[0]), static_cast<ai_real>(material.linear[1]),
                         static_cast<ai_real>(material.linear[2]), 1.0f);
    out->AddProperty(&base, 1, AI_MATKEY_BASE_COLOR);
    // OBJ/MTL stores display (sRGB) colours as diffuse.
    const aiColor3D diffuse(static_cast<ai_real>(material.srgb[0]), static_cast<ai_real>(material.srgb[1]),
                            static_cast<ai_real>(material.srgb[2]));
    out->AddProperty(&diffuse, 1, AI_MATKEY_COLOR_DIFFUSE);
    const auto opacity = static_cast<ai_real>(material.opacity);
    out->AddProperty(&opacity, 1, AI_MATKEY_OPACITY);
    const auto metallic = static_cast<ai_real>(material.metallic);
    out->AddProperty(&metallic, 1, AI_MATKEY_METALLIC_FACTOR);
    const auto roughness = static_cast<ai_real>(material.roughness);
    out->AddProperty(&roughness, 1, AI_MATKEY_ROUGHNESS_FACTOR);
    if (material.opacity < 1.0) {
        const aiString blend("BLEND");
        out->AddProperty(&blend, AI_MATKEY_GLTF_ALPHAMODE);
        // Panes are seen from both sides.
        const int twoSided = 1;
        out->AddProperty(&twoSided, 1, AI_MATKEY_TWOSIDED);
    }
    return out;
}

aiMesh* toAssimpMesh(const ExportMesh& mesh) {
    auto* out = new aiMesh();
    out->mName = aiString(mesh.name);
    out->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    out->mMaterialIndex = static_cast<unsigned int>(mesh.material);
    out->mNumVertices = static_cast<unsigned int>(mesh.positions.size());
    out->mVertices = new aiVector3D[mesh.positions.size()];
    out->mNormals = new aiVector3D[mesh.normals.size()];
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        out->mVertices[i] = aiVector3D(mesh.positions[i][0], mesh.positions[i][1], mesh.positions[i][2]);
        out->mNormals[i] = aiVector3D(mesh.normals[i][0], mesh.normals[i][1], mesh.normals[i][2]);
    }
    const std::size_t triangles = mesh.positions.size() / 3;
    out->mNumFaces = static_cast<unsigned int>(triangles);
    out->mFaces = new aiFace[triangles];
    for (std::size_t t = 0; t < triangles; ++t) {
        aiFace& face = out->mFaces[t];
        face.mNumIndices = 3;
        face.mIndices = new unsigned int[3];
        for (unsigned int k = 0; k < 3; ++k) face.mIndices[k] = static_cast<unsigned int>(3 * t + k);
    }
    return out;
}

// Depth first, so that mesh indices follow the node order.
aiNode* toAssimpNode(const ExportNode& node, std::vector<aiMesh*>& meshes) {
    auto* out = new aiNode(node.name);
    if (!node.meshes.empty()) {
        out->mNumMeshes = static_cast<unsigned int>(node.meshes.size());
        out->mMeshes = new unsigned int[node.meshes.size()];
        for (std::size_t i = 0; i < node.meshes.size(); ++i) {
            out->mMeshes[i] = static_cast<unsigned int>(meshes.size());
            meshes.push_back(toAssimpMesh(node.meshes[i]));
        }
    }
    if (!node.children.empty()) {
        std::vector<aiNode*> children;
        for (const ExportNode& child : node.children) children.push_back(toAssimpNode(child, meshes));
        out->addChildren(static_cast<unsigned int>(children.size()), children.data());
    }
    return out;
}

std::unique_ptr<aiScene> toAssimpScene(const ExportScene& scene) {
    auto out = std::make_unique<aiScene>();
    std::vector<aiMesh*> meshes;
    out->mRootNode = toAssimpNode(scene.root, meshes);
    out->mNumMeshes = static_cast<unsigned int>(meshes.size());
    out->mMeshes = new aiMesh*[meshes.size()];
    std::copy(meshes.begin(), meshes.end(), out->mMeshes);
    out->mNumMaterials = static_cast<unsigned int>(scene.materials.size());
    out->mMaterials = new aiMaterial*[scene.materials.size()];
    for (std::size_t i = 0; i < scene.materials.size(); ++i)
        out->mMaterials[i] = toAssimpMaterial(scene.materials[i]);
    return out;
}

}  // namespace

std::optional<std::vector<WrittenFile>> writeWithAssimp(const ExportScene& scene,
                                                        const std::string& formatId,
                                                        const std::string& path, std::string* error) {
    const std::unique_ptr<aiScene> assimpScene = toAssimpScene(scene);
    std::deque<WrittenFile> captured;
    {
        Assimp::Exporter exporter;
        exporter.SetIOHandler(new CaptureIoSystem(captured));  // the exporter owns and deletes it
        const aiReturn result = exporter.Export(assimpScene.get(), formatId.c_str(), path.c_str());
        if (result != aiReturn_SUCCESS) {
            if (error) *error = "assimp could not export '" + path + "' as " + formatId + ": " +
                                exporter.GetErrorString();
            return std::nullopt;
        }
    }
    std::vector<WrittenFile> files(std::make_move_iterator(captured.begin()),
                                   std::make_move_iterator(captured.end()));
    // The main file is the one asked for; assimp may open it after its side files.
    std::stable_partition(files.begin(), files.end(),
                          [&](const WrittenFile& file) { return file.path == path; });
    if (files.empty() || files.front().path != path) {
        if (error) *error = "assimp wrote no file for '" + path + "' (format " + formatId + ")";
        return std::nullopt;
    }
    return files;
}

}  // namespace libfloor
