// libFuzzer harness: JSON scenes (shading/scene/scene_json.hpp, read_scene_json).
//
// File names in a scene ("file" members of materials and light spectra — the only values the
// reader passes to the filesystem) resolve against the base directory, here an empty private
// temp folder, so relative names find nothing. So that no input reaches a file elsewhere (an
// absolute name, "../x"), an input whose JSON holds a "file" member with a string value
// containing '/' or '\' is skipped (return -1: not added to the corpus). The check decodes
// the JSON with the same nlohmann parser the reader uses, so escapes ("\/", "\u002f") are
// seen; text that does not parse goes to the reader unchanged (it rejects it before reading
// any file). Names without a separator still reach "no such file" / "not a regular file" ("..").
#include <nlohmann/json.hpp>
#include <vector>

#include "fuzz_common.hpp"
#include "shading/scene/scene_json.hpp"

namespace {

// Whether some "file" member, anywhere in root, names a path with a separator.
bool names_a_path(const nlohmann::json& root) {
  std::vector<const nlohmann::json*> stack{&root};
  while (!stack.empty()) {
    const nlohmann::json* node = stack.back();
    stack.pop_back();
    if (node->is_object()) {
      for (auto it = node->begin(); it != node->end(); ++it) {
        if (it.key() == "file" && it.value().is_string()) {
          const auto& name = it.value().get_ref<const std::string&>();
          if (name.find_first_of("/\\") != std::string::npos) return true;
        }
        stack.push_back(&it.value());
      }
    } else if (node->is_array()) {
      for (const auto& element : *node) stack.push_back(&element);
    }
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)specshade_fuzz::scratch_directory();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = specshade_fuzz::as_text(data, size);
  const nlohmann::json parsed = nlohmann::json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (!parsed.is_discarded() && names_a_path(parsed)) return -1;
  static const std::string base = specshade_fuzz::scratch_directory().string();
  specshade_fuzz::run_parser([&] { (void)specshade::read_scene_json(text, "fuzz.json", base); });
  return 0;
}
