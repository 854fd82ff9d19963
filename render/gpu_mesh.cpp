#include "render/gpu_mesh.h"

namespace render {

GpuMesh uploadMesh(const TriangleMesh& m) {
  GpuMesh g;
  g.count = static_cast<GLsizei>(m.indices.size());
  g.closed = m.closed;
  // position, normal and (for a textured mesh) texture coordinates, interleaved
  const bool uvs = !m.uvs.empty() && m.uvs.size() == m.positions.size();
  const int stride = uvs ? 8 : 6;
  std::vector<float> interleaved;
  interleaved.reserve(m.positions.size() * stride);
  for (size_t i = 0; i < m.positions.size(); ++i) {
    interleaved.insert(interleaved.end(), m.positions[i].data(), m.positions[i].data() + 3);
    interleaved.insert(interleaved.end(), m.normals[i].data(), m.normals[i].data() + 3);
    if (uvs) interleaved.insert(interleaved.end(), m.uvs[i].data(), m.uvs[i].data() + 2);
  }
  glGenVertexArrays(1, &g.vao);
  glBindVertexArray(g.vao);
  glGenBuffers(1, &g.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, g.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &g.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, g.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.indices.size() * sizeof(std::uint32_t)),
               m.indices.data(), GL_STATIC_DRAW);
  const GLsizei bytes = static_cast<GLsizei>(stride * sizeof(float));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, bytes, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, bytes, reinterpret_cast<void*>(3 * sizeof(float)));
  if (uvs) {
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, bytes, reinterpret_cast<void*>(6 * sizeof(float)));
  }
  glBindVertexArray(0);
  return g;
}

void releaseMesh(GpuMesh& g) {
  if (g.vbo) glDeleteBuffers(1, &g.vbo);
  if (g.ebo) glDeleteBuffers(1, &g.ebo);
  if (g.vao) glDeleteVertexArrays(1, &g.vao);
  g = GpuMesh{};
}

void drawMesh(const GpuMesh& g, GLsizei first, GLsizei count) {
  if (count <= 0) return;
  glBindVertexArray(g.vao);
  glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                 reinterpret_cast<void*>(static_cast<std::uintptr_t>(first) * sizeof(std::uint32_t)));
}

void DynamicMesh::create() {
  glGenVertexArrays(1, &mesh_.vao);
  glBindVertexArray(mesh_.vao);
  glGenBuffers(1, &mesh_.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, mesh_.vbo);
  glGenBuffers(1, &mesh_.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh_.ebo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
  glBindVertexArray(0);
}

void DynamicMesh::upload(const std::vector<Eigen::Vector3f>& positions, const std::vector<std::uint32_t>& indices) {
  glBindVertexArray(mesh_.vao);
  glBindBuffer(GL_ARRAY_BUFFER, mesh_.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(positions.size() * sizeof(Eigen::Vector3f)),
               positions.data(), GL_STREAM_DRAW);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)),
               indices.data(), GL_STREAM_DRAW);
  glBindVertexArray(0);
  mesh_.count = static_cast<GLsizei>(indices.size());
}

void DynamicMesh::draw(GLsizei first, GLsizei count) const { drawMesh(mesh_, first, count); }

void DynamicMesh::release() { releaseMesh(mesh_); }

}  // namespace render
