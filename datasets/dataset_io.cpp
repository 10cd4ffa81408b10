#include "dataset_io.hpp"

#include <BRepBuilderAPI_Copy.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRep_Tool.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Writer.hxx>
#include <StlAPI_Writer.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <charconv>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace demold::datasets {

void silence_occt_messages() {
  const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
  // Printers of every kind go: the default one is a Message_PrinterOStream
  // on std::cout, and nothing here wants OCCT's progress text.
  Message_SequenceOfPrinters& printers = messenger->ChangePrinters();
  printers.Clear();
}

void write_step(const TopoDS_Shape& shape, const std::string& path) {
  // Interface_Static is global state: set it on every call so that nothing
  // else in the process can have changed the schema or the unit under us.
  Interface_Static::SetCVal("write.step.schema", "AP214IS");
  Interface_Static::SetCVal("write.step.unit", "MM");
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");
  STEPControl_Writer writer;
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone)
    throw std::runtime_error("STEP transfer failed for " + path);
  if (writer.Write(path.c_str()) != IFSelect_RetDone)
    throw std::runtime_error("cannot write " + path);
}

void write_brep(const TopoDS_Shape& shape, const std::string& path) {
  if (!BRepTools::Write(shape, path.c_str()))
    throw std::runtime_error("cannot write " + path);
}

void write_iges(const TopoDS_Shape& shape, const std::string& path) {
  Interface_Static::SetIVal("write.iges.brep.mode", 1);
  IGESControl_Writer writer("MM", 1);
  if (!writer.AddShape(shape))
    throw std::runtime_error("IGES transfer failed for " + path);
  writer.ComputeModel();
  if (!writer.Write(path.c_str()))
    throw std::runtime_error("cannot write " + path);
}

size_t write_stl(const TopoDS_Shape& shape, const std::string& path,
                 double relative_deflection, double angular_deg, bool ascii) {
  // A copy, so that the caller's shape keeps its own triangulation.
  const TopoDS_Shape copy = BRepBuilderAPI_Copy(shape).Shape();
  BRepTools::Clean(copy);
  BRepMesh_IncrementalMesh mesher(copy, relative_deflection * shape_size(copy),
                                  false, angular_deg * M_PI / 180.0, true);
  if (!mesher.IsDone()) throw std::runtime_error("cannot mesh " + path);
  size_t triangles = 0;
  for (TopExp_Explorer it(copy, TopAbs_FACE); it.More(); it.Next()) {
    TopLoc_Location location;
    const Handle(Poly_Triangulation) t =
        BRep_Tool::Triangulation(TopoDS::Face(it.Current()), location);
    if (!t.IsNull()) triangles += t->NbTriangles();
  }
  StlAPI_Writer writer;
  writer.ASCIIMode() = ascii;
  if (!writer.Write(copy, path.c_str()))
    throw std::runtime_error("cannot write " + path);
  return triangles;
}

namespace {

nlohmann::ordered_json vec_json(const Vec3& v) {
  // + 0.0 turns -0.0 into 0.0, which reads better and compares the same.
  return nlohmann::ordered_json::array({v.x + 0.0, v.y + 0.0, v.z + 0.0});
}

}  // namespace

std::string expected_json(const LabelledPart& part) {
  using nlohmann::ordered_json;
  ordered_json doc;
  doc["name"] = part.name;
  doc["description"] = part.description;
  doc["direction"] = vec_json(part.direction);
  ordered_json faces = ordered_json::array();
  for (const ExpectedFace& f : part.faces) {
    ordered_json j;
    j["name"] = f.name;
    j["probe"] = vec_json(f.probe);
    j["normal"] = vec_json(f.normal);
    j["orientation"] = f.orientation;
    j["access"] = f.access;
    if (f.inaccessible_type) {
      if (*f.inaccessible_type == 0)
        j["inaccessible_type"] = nullptr;
      else
        j["inaccessible_type"] = *f.inaccessible_type;
    }
    if (f.boundary) {
      if (f.boundary->empty())
        j["boundary"] = nullptr;
      else
        j["boundary"] = *f.boundary;
    }
    if (!f.element.empty()) j["element"] = f.element;
    if (!f.regions.empty()) {
      ordered_json regions = ordered_json::array();
      for (const auto& [orientation, access] : f.regions)
        regions.push_back({{"orientation", orientation}, {"access", access}});
      j["regions"] = regions;
    }
    faces.push_back(j);
  }
  doc["faces"] = faces;
  return doc.dump(2) + "\n";
}

std::string format_direction(const Vec3& d) {
  std::string out;
  for (int i = 0; i < 3; ++i) {
    char buf[32];
    // Shortest round-trip form: obliques directions are not round numbers
    // and must read back bit-identical to the JSON's.
    const auto res = std::to_chars(buf, buf + sizeof buf, d[i]);
    if (i) out += ',';
    out.append(buf, res.ptr);
  }
  return out;
}

}  // namespace demold::datasets
