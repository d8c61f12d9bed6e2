#!/usr/bin/env python3
"""Regenerates engine/scene/builtin_scenes.cc from config/scenes/*.yaml (run after editing them;
tests/engine/scene checks that the embedded copies equal the files)."""
import pathlib

ROOT = pathlib.Path(__file__).resolve().parents[2]
NAMES = ["breakfast", "chemistry-lab", "supermarket-shelf"]


def ident(name):
    return "k" + "".join(w.capitalize() for w in name.split("-")) + "Yaml"


def main():
    out = ['#include "engine/scene/builtin_scenes.h"', "", "#include <map>", "",
           '#include "engine/scene/scene_yaml.h"', "", "namespace sherlock {", "namespace {", "",
           "// Copies of config/scenes/*.yaml, made by engine/scene/embed_scenes.py."]
    for name in NAMES:
        text = (ROOT / "config/scenes" / (name + ".yaml")).read_text()
        out += ['constexpr char %s[] = R"yaml(%s)yaml";' % (ident(name), text), ""]
    out += ["const std::map<std::string, std::string_view, std::less<>>& Scenes() {",
            "  static const std::map<std::string, std::string_view, std::less<>> scenes{"]
    out += ['      {"%s", %s},' % (name, ident(name)) for name in NAMES]
    out += ["  };", "  return scenes;", "}", "", "}  // namespace", ""]
    cc = ROOT / "engine/scene/builtin_scenes.cc"
    old = cc.read_text()
    tail = old[old.index("const std::vector<std::string>& BuiltinSceneNames()"):]
    cc.write_text("\n".join(out) + "\n" + tail)


if __name__ == "__main__":
    main()
