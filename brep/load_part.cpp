// load_part, the brep layer's public entry point: read the file, make and
// heal its solids, then prepare each one (mesh, samples, face graph). OCCT is
// silenced first so that the readers' chatter never reaches stdout, where
// demold writes its reports.
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Standard_Failure.hxx>
#include <Standard_OutOfMemory.hxx>
#include <mutex>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include "brep/prepare.hpp"
#include "brep/stages.hpp"
#include "demold/brep.hpp"
#include "demold/stage.hpp"

namespace demold {

void silence_occt_messages() {
  const Handle(Message_Messenger)& messenger = Message::DefaultMessenger();
  if (!messenger.IsNull()) messenger->ChangePrinters().Clear();
}

std::vector<FileSolid> read_solids(const std::string& path,
                                   const LoadParams& params, LoadResult& info) {
  info.format = format_of_path(path);

  enter_stage(Stage::kRead);
  brep_detail::Stopwatch read_watch;
  const TopoDS_Shape shape = read_shape(path, info.format, info.warnings);
  info.timings.read += read_watch.ms();

  enter_stage(Stage::kHeal);
  brep_detail::Stopwatch heal_watch;
  std::vector<TopoDS_Shape> solids;
  try {
    solids = make_solids(shape, info.warnings);
  } catch (const Error& error) {
    throw Error(error.kind(), "'" + path + "': " + error.what());
  } catch (const Standard_OutOfMemory&) {
    throw std::bad_alloc();
  } catch (const Standard_Failure& failure) {
    throw Error(ErrorKind::kNoSolid, "cannot collect the solids of '" + path +
                                        "': " + failure.GetMessageString());
  }

  std::vector<FileSolid> accepted;
  for (size_t i = 0; i < solids.size(); ++i) {
    const int32_t index = static_cast<int32_t>(i + 1);
    const std::string prefix = "solid " + std::to_string(index) + ": ";
    HealedSolid healed = heal_solid(solids[i], params.heal);
    if (!healed.valid) {
      const std::string message =
          "fails the validity check after healing (" + healed.problem + ")";
      if (!params.allow_invalid) {
        info.solid_errors.push_back(
            {index, ErrorKind::kInvalidShape,
             prefix + message + " (--allow-invalid analyzes it anyway)"});
        continue;
      }
      healed.warnings.push_back(message + "; analyzed anyway");
    }
    for (const std::string& warning : healed.warnings)
      info.warnings.push_back(prefix + warning);
    accepted.push_back({healed.shape, index, std::move(healed.warnings)});
  }
  info.timings.heal += heal_watch.ms();

  if (accepted.empty()) {
    std::string message = info.solid_errors.size() == 1
                              ? info.solid_errors.front().message
                              : "all " + std::to_string(solids.size()) +
                                    " solids fail the validity check; " +
                                    info.solid_errors.front().message;
    throw Error(ErrorKind::kInvalidShape, "'" + path + "': " + message);
  }
  return accepted;
}

LoadResult load_part(const std::string& path, const LoadParams& params) {
  static std::once_flag silenced;
  std::call_once(silenced, silence_occt_messages);

  LoadResult result;
  std::vector<FileSolid> solids = read_solids(path, params, result);
  for (FileSolid& solid : solids) {
    const std::string prefix =
        "solid " + std::to_string(solid.solid_index) + ": ";
    try {
      PartData part = prepare_solid(solid.shape, solid.solid_index, params,
                                    &result.timings);
      for (const std::string& warning : part.warnings)
        result.warnings.push_back(prefix + warning);
      // Healing remarks first: they happened first.
      part.warnings.insert(part.warnings.begin(), solid.warnings.begin(),
                           solid.warnings.end());
      result.solids.push_back(std::move(part));
    } catch (const Error& error) {
      result.solid_errors.push_back(
          {solid.solid_index, error.kind(), prefix + error.what()});
    } catch (const Standard_OutOfMemory&) {
      throw std::bad_alloc();
    } catch (const Standard_Failure& failure) {
      result.solid_errors.push_back(
          {solid.solid_index, ErrorKind::kInvalidShape,
           prefix + "cannot be prepared: " + failure.GetMessageString()});
    }
  }
  if (result.solids.empty()) {
    const SolidError& first = result.solid_errors.front();
    throw Error(first.kind, "'" + path + "': " + first.message);
  }
  return result;
}

}  // namespace demold
