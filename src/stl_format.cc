// STL reader, through OpenMesh.
//
// STL stores a float32 triangle soup (binary) or its text form (ASCII);
// OpenMesh's reader parses both and welds corners with identical coordinates
// into shared vertices.  Its standard importer would also "repair"
// non-manifold input behind our back, so a minimal importer that only
// records points and faces stands in for it: the validator then judges the
// soup like any other format's.
//
// OpenMesh's STL reader itself skips triangles that name the same welded
// vertex twice; such faces therefore never reach the validator.
#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/IO/importer/BaseImporter.hh>

#include "willmore/polygon_soup.h"

namespace willmore {
namespace {

using OpenMesh::EdgeHandle;
using OpenMesh::FaceHandle;
using OpenMesh::HalfedgeHandle;
using OpenMesh::Vec2f;
using OpenMesh::Vec3d;
using OpenMesh::Vec3f;
using OpenMesh::Vec3uc;
using OpenMesh::Vec4f;
using OpenMesh::Vec4uc;
using OpenMesh::VertexHandle;
using StatusInfo = OpenMesh::Attributes::StatusInfo;

class SoupImporter : public OpenMesh::IO::BaseImporter {
 public:
  explicit SoupImporter(PolygonSoup* soup) : soup_(soup) {}

  VertexHandle add_vertex(const Vec3f& p) override {
    return add_vertex(Vec3d(p[0], p[1], p[2]));
  }
  VertexHandle add_vertex(const Vec3d& p) override {
    soup_->AddPoint(Eigen::Vector3d(p[0], p[1], p[2]), 0);
    return VertexHandle(static_cast<int>(soup_->points.size()) - 1);
  }
  VertexHandle add_vertex() override { return add_vertex(Vec3d(0, 0, 0)); }
  FaceHandle add_face(const VHandles& indices) override {
    for (const VertexHandle& v : indices) soup_->AddCorner(v.idx());
    soup_->EndPolygon(0);
    return FaceHandle(static_cast<int>(soup_->num_polygons()) - 1);
  }
  void set_point(VertexHandle v, const Vec3f& p) override {
    soup_->points[v.idx()] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  size_t n_vertices() const override { return soup_->points.size(); }
  size_t n_faces() const override { return soup_->num_polygons(); }
  size_t n_edges() const override { return 0; }

  // Everything else a reader may hand over is of no use here.
  HalfedgeHandle add_edge(VertexHandle, VertexHandle) override {
    return HalfedgeHandle();
  }
  FaceHandle add_face(HalfedgeHandle) override { return FaceHandle(); }
  void add_face_texcoords(FaceHandle, VertexHandle,
                          const std::vector<Vec2f>&) override {}
  void add_face_texcoords(FaceHandle, VertexHandle,
                          const std::vector<Vec3f>&) override {}
  void set_face_texindex(FaceHandle, int) override {}
  void set_halfedge(VertexHandle, HalfedgeHandle) override {}
  void set_normal(VertexHandle, const Vec3f&) override {}
  void set_normal(VertexHandle, const Vec3d&) override {}
  void set_color(VertexHandle, const Vec3uc&) override {}
  void set_color(VertexHandle, const Vec4uc&) override {}
  void set_color(VertexHandle, const Vec3f&) override {}
  void set_color(VertexHandle, const Vec4f&) override {}
  void set_texcoord(VertexHandle, const Vec2f&) override {}
  void set_status(VertexHandle, const StatusInfo&) override {}
  void set_next(HalfedgeHandle, HalfedgeHandle) override {}
  void set_face(HalfedgeHandle, FaceHandle) override {}
  void request_face_texcoords2D() override {}
  void set_texcoord(HalfedgeHandle, const Vec2f&) override {}
  void set_texcoord(VertexHandle, const Vec3f&) override {}
  void set_texcoord(HalfedgeHandle, const Vec3f&) override {}
  void set_status(HalfedgeHandle, const StatusInfo&) override {}
  void set_color(EdgeHandle, const Vec3uc&) override {}
  void set_color(EdgeHandle, const Vec4uc&) override {}
  void set_color(EdgeHandle, const Vec3f&) override {}
  void set_color(EdgeHandle, const Vec4f&) override {}
  void set_status(EdgeHandle, const StatusInfo&) override {}
  void set_normal(FaceHandle, const Vec3f&) override {}
  void set_normal(FaceHandle, const Vec3d&) override {}
  void set_color(FaceHandle, const Vec3uc&) override {}
  void set_color(FaceHandle, const Vec4uc&) override {}
  void set_color(FaceHandle, const Vec3f&) override {}
  void set_color(FaceHandle, const Vec4f&) override {}
  void set_status(FaceHandle, const StatusInfo&) override {}
  void add_texture_information(int, std::string) override {}

 private:
  PolygonSoup* soup_;
};

}  // namespace

PolygonSoup ReadStl(const std::string& path) {
  PolygonSoup soup;
  SoupImporter importer(&soup);
  OpenMesh::IO::Options options;
  if (!OpenMesh::IO::IOManager().read(path, importer, options) ||
      soup.num_polygons() == 0) {
    throw InputError(path + ": not a readable STL file");
  }
  return soup;
}

}  // namespace willmore
