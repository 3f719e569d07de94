// `import mien`: the model, the plugins and the offscreen renderer from Python (pybind11). A
// thin layer: every function is one the command line uses, so a script gets the same results
// and the same error messages (FileFormatError -> mien.FileFormatError, a ValueError).
//
// Arrays: a pose's positions and normals are NumPy views (N x 3 float32) of the evaluated face's
// own storage, no copies: Eigen's 3 x N column-major matrix is exactly N x 3 row-major. A view
// keeps its Pose alive; evaluating `into=` an existing Pose overwrites its arrays in place.

#include "common/DocumentLoader.h"
#include "model/base/FileFormatError.h"
#include "model/base/Version.h"
#include "model/generator/DefaultFace.h"
#include "model/pose/PoseEvaluator.h"
#include "render/Camera.h"
#include "render/DisplaySettings.h"
#include "render/FaceScene.h"
#include "render/OffscreenRenderer.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstring>
#include <memory>
#include <optional>

namespace py = pybind11;

namespace
{

using namespace mien;

// A document with what posing it needs, built once: its primitives and an evaluator.
class Face
{
public:
  explicit Face(model::Document document, std::vector<std::string> warnings = {})
    : document_(std::make_shared<model::Document>(std::move(document)))
    , primitives_(document_->buildPrimitives())
    , warnings_(std::move(warnings))
  {
  }

  const model::Document& document() const { return *document_; }
  const model::PrimitiveSet& primitives() const { return primitives_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  model::PoseEvaluator& evaluator()
  {
    if (!evaluator_)
    {
      evaluator_ = std::make_unique<model::PoseEvaluator>(document_->face);
    }
    return *evaluator_;
  }

  // The defaults, overridden by `values` (primitive name -> value); an unknown name is a KeyError
  // naming the primitives the face has.
  model::PrimitiveValues valuesOf(const std::map<std::string, float>& values) const
  {
    model::PrimitiveValues out = primitives_.defaults();
    for (const auto& [name, value] : values)
    {
      const std::optional<int> index = primitives_.find(name);
      if (!index)
      {
        throw py::key_error("no primitive \"" + name + "\" (the face's primitives: face.primitives)");
      }
      out[static_cast<size_t>(*index)] = value;
    }
    return out;
  }

  std::map<std::string, float> namedValues(const model::PrimitiveValues& values) const
  {
    std::map<std::string, float> out;
    for (int i = 0; i < primitives_.size(); ++i)
    {
      out[primitives_[i].name] = values[static_cast<size_t>(i)];
    }
    return out;
  }

private:
  std::shared_ptr<model::Document> document_;
  model::PrimitiveSet primitives_;
  std::vector<std::string> warnings_;
  std::unique_ptr<model::PoseEvaluator> evaluator_;
};

struct Pose
{
  model::PosedFace posed;
};

// An N x 3 float32 view of a 3 x N matrix, kept alive by `owner`.
py::array_t<float> view(Eigen::Matrix3Xf& m, py::handle owner)
{
  return py::array_t<float>({static_cast<py::ssize_t>(m.cols()), py::ssize_t{3}},
                            {static_cast<py::ssize_t>(3 * sizeof(float)), static_cast<py::ssize_t>(sizeof(float))},
                            m.data(), owner);
}

py::array_t<int> trianglesOf(const Eigen::Matrix3Xi& t)
{
  py::array_t<int> out({static_cast<py::ssize_t>(t.cols()), py::ssize_t{3}});
  std::memcpy(out.mutable_data(), t.data(), sizeof(int) * static_cast<size_t>(t.size()));
  return out;
}

Pose& evaluate(Face& face, const std::map<std::string, float>& values, Pose* into, std::unique_ptr<Pose>& fresh)
{
  Pose& pose = into != nullptr ? *into : *(fresh = std::make_unique<Pose>());
  const model::PrimitiveValues v = face.valuesOf(values);
  py::gil_scoped_release release; // the evaluator's threads need no Python
  face.evaluator().evaluate(v, pose.posed);
  return pose;
}

py::array_t<std::uint8_t> renderImage(Face& face, const std::map<std::string, float>& values, const std::string& camera,
                                      std::pair<int, int> size, const std::string& display)
{
  const auto preset = render::cameraPresetFromName(camera);
  if (!preset)
  {
    throw py::value_error("camera: expected front, left, right, three-quarter or top, got \"" + camera + "\"");
  }
  const auto mode = render::displayModeFromName(display);
  if (!mode)
  {
    throw py::value_error("display: expected " + render::displayModeNames() + ", got \"" + display + "\"");
  }
  if (size.first < 16 || size.second < 16 || size.first > 8192 || size.second > 8192)
  {
    throw py::value_error("size: expected (width, height) between 16 and 8192");
  }
  const model::PrimitiveValues v = face.valuesOf(values);
  render::RgbImage image;
  {
    py::gil_scoped_release release;
    render::OffscreenRenderer window(size.first, size.second);
    render::FaceScene scene(face.document().face);
    render::DisplaySettings settings;
    settings.mode = *mode;
    scene.setDisplay(settings);
    scene.addTo(window.renderer());
    model::PosedFace posed;
    face.evaluator().evaluate(v, posed);
    scene.setPose(posed, v);
    render::applyCameraPreset(window.renderer(), *preset);
    image = window.grab(); // top row first
  }
  py::array_t<std::uint8_t> out({image.height, image.width, 3});
  std::memcpy(out.mutable_data(), image.pixels.data(), image.pixels.size());
  return out;
}

} // namespace

PYBIND11_MODULE(mien, m)
{
  m.doc() = "Mien: facial expressions with simulated muscles (Waters' linear, sphincter and sheet muscles).";
  m.attr("__version__") = mien::version();
  // Every reader's error, with the command line's message; a ValueError to code that expects one.
  py::register_exception<model::FileFormatError>(m, "FileFormatError", PyExc_ValueError);

  py::class_<Pose>(m, "Pose", "An evaluated pose: the skin's and eyeballs' positions and normals.")
    .def(py::init<>())
    .def_property_readonly(
      "positions", [](py::object self) { return view(self.cast<Pose&>().posed.positions, self); },
      "The skin's vertex positions, an N x 3 float32 array (a view: no copy).")
    .def_property_readonly(
      "normals", [](py::object self) { return view(self.cast<Pose&>().posed.normals, self); },
      "The skin's vertex normals, N x 3 float32 (unit length).")
    .def_property_readonly(
      "left_eye", [](py::object self) { return view(self.cast<Pose&>().posed.leftEyePositions, self); },
      "The left eyeball's vertex positions (the subject's left), M x 3 float32.")
    .def_property_readonly(
      "right_eye", [](py::object self) { return view(self.cast<Pose&>().posed.rightEyePositions, self); },
      "The right eyeball's vertex positions, M x 3 float32.");

  py::class_<Face>(m, "Face", "A face: its mesh, rig, expression library and clips (a Mien document).")
    .def_property_readonly("vertex_count", [](const Face& f) { return f.document().face.mesh.vertexCount(); })
    .def_property_readonly("triangle_count", [](const Face& f) { return f.document().face.mesh.triangleCount(); })
    .def_property_readonly(
      "triangles", [](const Face& f) { return trianglesOf(f.document().face.mesh.triangles()); },
      "The skin's triangles, a T x 3 int32 array of vertex indices (a copy).")
    .def_property_readonly(
      "rest_positions",
      [](const Face& f) {
        const Eigen::Matrix3Xf& rest = f.document().face.mesh.restPositions();
        py::array_t<float> out({static_cast<py::ssize_t>(rest.cols()), py::ssize_t{3}});
        std::memcpy(out.mutable_data(), rest.data(), sizeof(float) * static_cast<size_t>(rest.size()));
        return out;
      },
      "The skin at rest, N x 3 float32 (a copy).")
    .def_property_readonly(
      "primitives",
      [](const Face& f) {
        std::vector<std::string> names;
        for (const auto& info : f.primitives().all())
        {
          names.push_back(info.name);
        }
        return names;
      },
      "The primitives' names, in order: the muscles' contractions, then jaw, eyelids, gaze, head.")
    .def(
      "primitive",
      [](const Face& f, const std::string& name) {
        const std::optional<int> i = f.primitives().find(name);
        if (!i)
        {
          throw py::key_error("no primitive \"" + name + "\"");
        }
        const model::PrimitiveInfo& info = f.primitives()[*i];
        return py::dict(py::arg("name") = info.name, py::arg("unit") = info.unit, py::arg("group") = info.group,
                        py::arg("usual_min") = info.usualMin, py::arg("usual_max") = info.usualMax,
                        py::arg("default") = info.defaultValue, py::arg("mirror") = info.mirror);
      },
      py::arg("name"), "A primitive's unit, group, usual range, default and mirror.")
    .def(
      "defaults", [](const Face& f) { return f.namedValues(f.primitives().defaults()); },
      "Every primitive's default value, by name.")
    .def_property_readonly(
      "library",
      [](const Face& f) {
        std::vector<std::string> names;
        for (const auto& e : f.document().library.expressions())
        {
          names.push_back(e.name);
        }
        return names;
      },
      "The expression library's names, in order.")
    .def(
      "expression",
      [](const Face& f, const std::string& name) {
        const model::Expression* e = f.document().library.find(name);
        if (e == nullptr)
        {
          throw py::key_error("no expression \"" + name + "\" in the library");
        }
        return f.namedValues(model::toValues(*e, f.primitives()));
      },
      py::arg("name"), "The pose an expression asks for: every primitive's value, by name.")
    .def_property_readonly(
      "clips",
      [](const Face& f) {
        std::vector<std::string> names;
        for (const auto& c : f.document().clips)
        {
          names.push_back(c.name);
        }
        return names;
      },
      "The clips' names.")
    .def(
      "clip",
      [](const Face& f, const std::string& name, double time) {
        for (const model::Clip& c : f.document().clips)
        {
          if (c.name == name)
          {
            return f.namedValues(c.evaluate(time, f.primitives(), f.primitives().defaults()));
          }
        }
        throw py::key_error("no clip \"" + name + "\"");
      },
      py::arg("name"), py::arg("time"), "A clip's primitive values at `time` (seconds), by name.")
    .def(
      "clip_range",
      [](const Face& f, const std::string& name) {
        for (const model::Clip& c : f.document().clips)
        {
          if (c.name == name)
          {
            return std::tuple(c.startTime(), c.endTime(), c.fps);
          }
        }
        throw py::key_error("no clip \"" + name + "\"");
      },
      py::arg("name"), "A clip's (start, end, fps).")
    .def(
      "evaluate",
      [](py::object self, const std::map<std::string, float>& values, Pose* into) -> py::object {
        std::unique_ptr<Pose> fresh;
        Pose& pose = evaluate(self.cast<Face&>(), values, into, fresh);
        return fresh ? py::cast(std::move(fresh)) : py::cast(&pose, py::return_value_policy::reference);
      },
      py::arg("values") = std::map<std::string, float>{}, py::arg("into") = nullptr,
      "The pose of these primitive values (name -> value; the rest at their defaults). With `into`, "
      "that Pose's arrays are overwritten (no allocation) and it is returned.")
    .def("render", &renderImage, py::arg("values") = std::map<std::string, float>{}, py::arg("camera") = "front",
         py::arg("size") = std::pair(512, 512), py::arg("display") = "smooth",
         "An offscreen image of the posed face, an H x W x 3 uint8 array (needs an X server).")
    .def(
      "save", [](const Face& f, const std::filesystem::path& path) { model::saveProject(f.document(), path); },
      py::arg("path"), "Saves the face as a Mien project (atomically: written beside, then renamed).")
    .def_property_readonly("warnings", &Face::warnings, "What the reader noticed when the face was loaded.");

  m.def(
    "default_face",
    [](int triangles) {
      if (triangles < 2000 || triangles > 4'000'000)
      {
        throw py::value_error("triangles: expected 2000 to 4000000, got " + std::to_string(triangles));
      }
      model::HeadParameters parameters;
      parameters.triangles = triangles;
      return Face(model::defaultDocument(parameters));
    },
    py::arg("triangles") = model::HeadParameters{}.triangles,
    "The built-in face: a generated head with its muscles, tags, eyes, expression library and clips, "
    "of about `triangles` skin triangles.");
  m.def(
    "load",
    [](const std::filesystem::path& path, const std::string& importer) {
      model::LoadedProject loaded = app::loadDocument(path, importer);
      return Face(std::move(loaded.document), std::move(loaded.warnings));
    },
    py::arg("path"), py::arg("importer") = "",
    "A project (.mien), Waters' face data or any mesh an importer reads (OBJ, PLY, STL, glTF, ...). "
    "Raises mien.FileFormatError naming the file and what was expected.");
}
