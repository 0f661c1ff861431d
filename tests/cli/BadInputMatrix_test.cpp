// The bad-input matrix: one row per hostile input a user can give the CLI, with the exit code and
// the words the message must hold. Every row must end in exit 2 with its message on stderr and
// nothing on stdout (a bug would be exit 1 "internal error"), within the runner's time. Files are
// written to a scratch folder; the rows run on every hardware thread.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/CliRunner.h"
#include "common/ParallelCases.h"

namespace {

namespace fs = std::filesystem;
using sensorplan::test::cliScratch;
using sensorplan::test::runCli;

const fs::path& dir() {
    static const fs::path d = [] {
        const fs::path p = cliScratch() / "bad-input";
        fs::create_directories(p);
        return p;
    }();
    return d;
}

std::string file(const std::string& name, const std::string& text) {
    const fs::path p = dir() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

const std::string kMap = "type octile\nheight 4\nwidth 5\nmap\n.....\n.@@@.\n.....\n.....\n";

/// The 2-link scene of the scene tests, with @p from replaced by @p to.
std::string scene(const std::string& name, const std::string& from = "", const std::string& to = "") {
    std::string text =
        "arm:\n"
        "  type: planar\n"
        "  links:\n"
        "    - {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}\n"
        "    - {length: 5, limits: [-2.0944, 2.0944], geometry: [{type: capsule, radius: 0.2}]}\n"
        "obstacles:\n"
        "  - {type: box, name: block, size: [1, 1, 2], xyz: [7, 0, 0]}\n"
        "task_grid: {center: [0, 0], cells: [20, 20], cell_size: 1}\n"
        "graph: {type: sheets}\n"
        "motion: {resolution: 0.02}\n"
        "start: [1.0, 0.5]\n"
        "goal: {point: [-3.5, 6.5]}\n";
    if (!from.empty()) {
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << name << ": no \"" << from << "\"";
        if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    return file(name + ".yaml", text);
}

/// A URDF scene (tests/data/urdf/planar3.urdf copied beside it) with @p urdf as the arm's file text.
std::string urdfScene(const std::string& name, const std::string& urdf) {
    const std::string u = file(name + ".urdf", urdf);
    return file(name + ".yaml", "arm: {type: urdf, urdf: " + u +
                                    ", base_link: base_link, tip_link: tool}\n"
                                    "task_grid: {center: [0, 0], cells: [8, 8], cell_size: 0.5}\n"
                                    "graph: {type: lattice, steps: 9}\nstart: [0, 0]\n");
}

const std::string kTwoJointUrdf =
    "<robot name=\"r\">\n"
    " <link name=\"base_link\"/>\n"
    " <joint name=\"j1\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"l1\"/>"
    "<axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>\n"
    " <link name=\"l1\"><collision><origin xyz=\"0.5 0 0\"/><geometry><box size=\"1 0.1 0.1\"/></geometry>"
    "</collision></link>\n"
    " <joint name=\"j2\" type=\"revolute\"><parent link=\"l1\"/><child link=\"tool\"/><origin xyz=\"1 0 0\"/>"
    "<axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>\n"
    " <link name=\"tool\"/>\n"
    "</robot>\n";

/// A scene of kTwoJointUrdf (written as NAME.urdf) with @p arm more arm keys, @p rest more lines.
std::string toolScene(const std::string& name, const std::string& arm, const std::string& rest = "",
                      const std::string& start = "[0, 0]") {
    const std::string u = file(name + ".urdf", kTwoJointUrdf);
    return file(name + ".yaml", "arm: {type: urdf, urdf: " + u + ", base_link: base_link, tip_link: tool" +
                                    (arm.empty() ? "" : ", " + arm) +
                                    "}\n"
                                    "task_grid: {center: [0, 0], cells: [8, 8], cell_size: 0.5}\n"
                                    "graph: {type: lattice, steps: 9}\nstart: " +
                                    start + "\n" + rest);
}

/// The 2-link scene with one more obstacle, the mesh file @p mesh.
std::string meshScene(const std::string& name, const std::string& mesh) {
    return scene(name, "obstacles:\n", "obstacles:\n  - {type: mesh, name: m, file: " + mesh + ", xyz: [0, 9, 0]}\n");
}

/// A file of @p bytes zero bytes that takes no room on disk (a sparse file).
std::string sparseFile(const std::string& name, std::uintmax_t bytes) {
    const std::string p = file(name, "");
    fs::resize_file(p, bytes);
    return p;
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "no \"" << from << "\"";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

struct Row {
    std::string name;
    std::vector<std::string> args;
    std::vector<std::string> words;  ///< each must be in stderr
    int timeoutSeconds = 30;         ///< the longest the refusal may take
};

/// environments/meshes/box.dae with the first @p from replaced by @p to, written as @p name.
std::string boxDae(const std::string& name, const std::string& from, const std::string& to) {
    std::ifstream in(std::string(SENSORPLAN_SOURCE_DIR) + "/environments/meshes/box.dae", std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << name << ": no \"" << from << "\"";
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return file(name, text);
}

std::vector<Row> rows() {
    const std::string map = file("ok.map", kMap);
    const auto grid = [&](const std::string& m, std::vector<std::string> extra = {}) {
        std::vector<std::string> a = {"grid", "--map", m, "--algorithm", "osp", "--start", "0,0", "--goal", "4,3"};
        a.insert(a.end(), extra.begin(), extra.end());
        return a;
    };
    const auto gridWith = [&](std::vector<std::string> a) {
        std::vector<std::string> out = {"grid", "--map", map};
        out.insert(out.end(), a.begin(), a.end());
        return out;
    };
    const auto plan = [](const std::string& s) { return std::vector<std::string>{"plan", "--scene", s}; };
    const std::string unreadable = file("unreadable.map", kMap);
    ::chmod(unreadable.c_str(), 0);
    const std::string fifo = (dir() / "fifo.map").string();
    ::mkfifo(fifo.c_str(), 0600);
    // Symbolic link loops: a mesh that is one (loop-a -> loop-b -> loop-a), and one inside a package.
    std::error_code ignored;
    const fs::path loopA = dir() / "loop-a.stl", loopB = dir() / "loop-b.stl", pkgLoop = dir() / "pkgloop" / "m.stl";
    fs::create_directories(pkgLoop.parent_path(), ignored);
    fs::create_symlink(loopB, loopA, ignored);
    fs::create_symlink(loopA, loopB, ignored);
    fs::create_symlink(pkgLoop, pkgLoop, ignored);
    const auto urdfMesh = [&](const std::string& name, const std::string& uri) {
        return plan(
            urdfScene(name, replaced(kTwoJointUrdf, "<box size=\"1 0.1 0.1\"/>", "<mesh filename=\"" + uri + "\"/>")));
    };
    // A second parent joint of link l1, named to sort before or after j1 (urdfdom kept the last).
    const auto secondParent = [&](const std::string& joint) {
        return replaced(kTwoJointUrdf, " <link name=\"tool\"/>\n",
                        " <link name=\"tool\"/>\n <joint name=\"" + joint +
                            "\" type=\"fixed\"><parent link=\"base_link\"/><child link=\"l1\"/></joint>\n");
    };
    std::vector<Row> r = {
        // ---- grid maps: files
        {"map missing", grid((dir() / "nope.map").string()), {"nope.map", "no such file"}},
        {"map empty", grid(file("empty.map", "")), {"empty.map"}},
        {"map binary", grid(file("binary.map", std::string("\x89PNG\r\n\x1a\n\0\0\0", 11))), {"binary.map"}},
        {"map truncated", grid(file("trunc.map", "type octile\nheight 4\nwidth 5\nmap\n.....\n")), {"trunc.map"}},
        {"map a folder", grid(dir().string()), {"directory"}},
        {"map a FIFO", grid(fifo), {"fifo.map", "not a regular file"}},
        {"map a device", grid("/dev/zero"), {"/dev/zero", "not a regular file"}},
        {"map huge dimensions",
         grid(file("huge.map", "type octile\nheight 100000\nwidth 100000\nmap\n")),
         {"huge.map"}},
        {"map negative height", grid(file("neg.map", "type octile\nheight -4\nwidth 5\nmap\n")), {"neg.map", "height"}},
        {"map width mismatch",
         grid(file("wide.map", "type octile\nheight 2\nwidth 5\nmap\n......\n.....\n")),
         {"wide.map"}},
        // ---- grid options
        {"start blocked", gridWith({"--algorithm", "osp", "--start", "1,1", "--goal", "4,3"}), {"--start", "1,1"}},
        {"start outside", gridWith({"--algorithm", "osp", "--start", "9,9", "--goal", "4,3"}), {"--start", "9,9"}},
        {"start negative", gridWith({"--algorithm", "osp", "--start", "-1,0", "--goal", "4,3"}), {"--start"}},
        {"start not a number", gridWith({"--algorithm", "osp", "--start", "a,b", "--goal", "4,3"}), {"--start", "a"}},
        {"start three numbers", gridWith({"--algorithm", "osp", "--start", "1,2,3", "--goal", "4,3"}), {"--start"}},
        {"start huge number",
         gridWith({"--algorithm", "osp", "--start", "99999999999999999999,0", "--goal", "4,3"}),
         {"--start", "not an integer in range"}},
        {"goal blocked", gridWith({"--algorithm", "osp", "--start", "0,0", "--goal", "2,1"}), {"--goal", "2,1"}},
        {"goal missing for find-goal", gridWith({"--algorithm", "osp", "--start", "0,0"}), {"--goal"}},
        {"goal given for coverage",
         gridWith({"--algorithm", "cover-osp", "--start", "0,0", "--goal", "4,3"}),
         {"goal"}},
        {"unknown algorithm", gridWith({"--algorithm", "astar", "--start", "0,0", "--goal", "4,3"}), {"astar"}},
        {"unknown marking", grid(map, {"--marking", "lazy"}), {"lazy"}},
        {"unknown preference",
         gridWith({"--algorithm", "cell-closing", "--start", "0,0", "--preference", "spiral"}),
         {"--preference \"spiral\": unknown cell-closing preference scheme 'spiral'"}},
        {"seed not a number",
         gridWith({"--algorithm", "cell-closing", "--start", "0,0", "--preference", "random", "--seed", "-1"}),
         {"--seed \"-1\": expected an integer from 0 to 18446744073709551615"}},
        {"picture bad extension", grid(map, {"--picture", (dir() / "p.bmp").string()}), {"p.bmp"}},
        {"viewer bad extension", grid(map, {"--viewer", (dir() / "v.htm").string()}), {"--viewer", "v.htm"}},
        {"unknown option", grid(map, {"--frobnicate"}), {"--frobnicate"}},
        // ---- scene files
        {"scene missing", plan((dir() / "none.yaml").string()), {"none.yaml"}},
        {"scene empty", plan(file("empty.yaml", "")), {"empty.yaml", "empty"}},
        {"scene binary", plan(file("binary.yaml", std::string("\0\1\2\3\xff\xfe", 6))), {"binary.yaml", "\\x01"}},
        {"scene not YAML", plan(file("broken.yaml", "arm: [1, 2\n")), {"broken.yaml", "not valid YAML"}},
        {"scene a folder", plan(dir().string()), {"is a folder"}},
        {"scene a FIFO", plan(fifo), {"not a regular file"}},
        {"scene a device", plan("/dev/zero"), {"not a regular file"}},
        {"scene a stray comma", plan(file("comma.yaml", "name: a\n---\n,\n")), {"comma.yaml:3", "unexpected ','"}},
        {"scene two documents", plan(file("two.yaml", "name: a\n---\nname: b\n")), {"two.yaml:3", "2 YAML documents"}},
        {"scene unknown key", plan(scene("unknown", "motion:", "mtion:")), {"mtion", "unknown"}},
        {"scene duplicate key",
         plan(scene("dup", "graph: {type: sheets}", "graph: {type: sheets}\ngraph: {type: sheets}")),
         {"graph", "twice"}},
        {"link length negative", plan(scene("neglen", "{length: 5,", "{length: -5,")), {"length", "-5"}},
        {"link length NaN", plan(scene("nanlen", "{length: 5,", "{length: .nan,")), {"length", "nan"}},
        {"link length infinite", plan(scene("inflen", "{length: 5,", "{length: .inf,")), {"length", "inf"}},
        {"link length huge", plan(scene("hugelen", "{length: 5,", "{length: 1e300,")), {"length", "at most 10000 m"}},
        {"box huge", plan(scene("hugebox", "size: [1,", "size: [1e308,")), {"size[0]", "at most 10000 m"}},
        {"capsule radius huge", plan(scene("hugecap", "radius: 0.2", "radius: 1e308")), {"radius", "at most 10000 m"}},
        {"resolution tiny",
         plan(scene("tinyres", "resolution: 0.02", "resolution: 5e-324")),
         {"motion.resolution", "between 0.0001 and 1"}},
        {"resolution huge",
         plan(scene("hugeres", "resolution: 0.02", "resolution: 1e300")),
         {"motion.resolution", "between 0.0001 and 1"}},
        {"cells zero", plan(scene("zerocells", "cells: [20, 20]", "cells: [0, 20]")), {"cells"}},
        {"limits reversed", plan(scene("revlim", "limits: [-2.0944, 2.0944]", "limits: [2, -2]")), {"limits"}},
        {"start wrong length", plan(scene("startlen", "start: [1.0, 0.5]", "start: [1.0]")), {"start", "2 values"}},
        {"start NaN", plan(scene("startnan", "start: [1.0, 0.5]", "start: [.nan, 0.5]")), {"start"}},
        {"start outside limits",
         plan(scene("startlim", "start: [1.0, 0.5]", "start: [1.0, 2.5]")),
         {"start[1]", "outside its limits"}},
        {"start in collision",
         plan(scene("startcol", "xyz: [7, 0, 0]", "xyz: [1.35, 2.1, 0]")),
         {"start", "collision"}},
        {"goal out of reach",
         plan(scene("goalreach", "point: [-3.5, 6.5]", "point: [9.5, 9.5]")),
         {"goal.point", "out of reach"}},
        {"goal outside the grid",
         plan(scene("goalgrid", "point: [-3.5, 6.5]", "point: [30, 0]")),
         {"goal.point", "outside the task grid"}},
        {"goal wrong length",
         plan(scene("goallen", "goal: {point: [-3.5, 6.5]}", "goal: {joints: [1]}")),
         {"goal.joints"}},
        {"point goal near too many settings of a lattice above 2^22",
         plan(scene("biglat", "graph: {type: sheets}", "graph: {type: lattice, steps: [40000, 40000]}")),
         {"graph.steps", "1.6e+09 vertices", "4194304", "more than 67108864 joint settings", "goal: {joints: [...]}"},
         // The refusal comes once the walk has visited its bound of 67 M joint settings: 3.5 s in
         // Release, over 30 s under the sanitizers with another row beside it.
         120},
        {"cover on a lattice above 2^22",
         {"cover", "--scene",
          scene("bigcover",
                "graph: {type: sheets}\nmotion: {resolution: 0.02}\nstart: [1.0, 0.5]\ngoal: {point: [-3.5, 6.5]}\n",
                "graph: {type: lattice, steps: [3000, 3000]}\nmotion: {resolution: 0.02}\nstart: [1.0, 0.5]\n")},
         {"graph.steps", "9e+06 vertices", "4194304", "cover needs the task cell of every vertex"}},
        {"mesh missing",
         plan(scene("nomesh", "obstacles:\n", "obstacles:\n  - {type: mesh, name: m, file: gone.stl}\n")),
         {"gone.stl"}},
        {"mesh corrupt",
         plan(scene("badmesh", "obstacles:\n",
                    "obstacles:\n  - {type: mesh, name: m, file: " + std::string(SENSORPLAN_SOURCE_DIR) +
                        "/tests/data/meshes/corrupt.stl}\n")),
         {"corrupt.stl"}},
        {"mesh empty",
         plan(scene("emptymesh", "obstacles:\n",
                    "obstacles:\n  - {type: mesh, name: m, file: " + std::string(SENSORPLAN_SOURCE_DIR) +
                        "/tests/data/meshes/empty.stl}\n")),
         {"empty.stl"}},
        {"mesh PLY header without end_header",
         plan(scene("plyheader", "obstacles:\n",
                    "obstacles:\n  - {type: mesh, name: m, file: " + std::string(SENSORPLAN_SOURCE_DIR) +
                        "/tests/data/meshes/no-end-header.ply}\n")),
         {"no-end-header.ply", "line 9 of the PLY header: unknown keyword \"0\""}},
        {"mesh Collada index no number",
         plan(scene("daeindex", "obstacles:\n",
                    "obstacles:\n  - {type: mesh, name: m, file: " + boxDae("xgl.dae", "<p>0 ", "<p>xgl0 ") + "}\n")),
         {"xgl.dae", "<p> holds \"xgl0\""}},
        // ---- URDF arms
        {"urdf missing link",
         plan(urdfScene("nolink", replaced(kTwoJointUrdf, " <link name=\"tool\"/>\n", ""))),
         {"nolink.urdf"}},
        {"urdf cycle",
         plan(urdfScene("cycle", replaced(kTwoJointUrdf, "<parent link=\"base_link\"/>", "<parent link=\"tool\"/>"))),
         {"cycle.urdf", "cycle"}},
        {"urdf revolute without limits",
         plan(urdfScene("nolimit", replaced(kTwoJointUrdf,
                                            "<limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>\n "
                                            "<link name=\"l1\">",
                                            "</joint>\n <link name=\"l1\">"))),
         {"nolimit.urdf", "j1"}},
        {"urdf not XML", plan(urdfScene("notxml", "<robot name=\"r\"><link")), {"notxml.urdf"}},
        {"urdf missing mesh",
         plan(urdfScene("urdfmesh",
                        replaced(kTwoJointUrdf, "<box size=\"1 0.1 0.1\"/>", "<mesh filename=\"gone.dae\"/>"))),
         {"gone.dae"}},
        {"urdf missing tip",
         plan(file("notip.yaml", "arm: {type: urdf, urdf: " + file("notip.urdf", kTwoJointUrdf) +
                                     ", base_link: base_link, tip_link: hand}\n"
                                     "task_grid: {center: [0, 0], cells: [8, 8], cell_size: 0.5}\n"
                                     "graph: {type: lattice, steps: 9}\nstart: [0, 0]\n")),
         {"hand"}},
        {"urdf from a device",
         plan(file("udev.yaml",
                   "arm: {type: urdf, urdf: /dev/zero, base_link: base_link, tip_link: tool}\n"
                   "task_grid: {center: [0, 0], cells: [8, 8], cell_size: 0.5}\n"
                   "graph: {type: lattice, steps: 9}\nstart: [0, 0]\n")),
         {"udev.yaml:1: arm.urdf: the URDF file /dev/zero is not a regular file (a FIFO, device or socket)"}},
        {"urdf a folder",
         plan(file("udir.yaml",
                   "arm: {type: urdf, urdf: /tmp, base_link: base_link, tip_link: tool}\n"
                   "task_grid: {center: [0, 0], cells: [8, 8], cell_size: 0.5}\n"
                   "graph: {type: lattice, steps: 9}\nstart: [0, 0]\n")),
         {"udir.yaml:1: arm.urdf: the URDF file /tmp is a folder"}},
        // ---- harden: URDF numbers (issue 14 item 1), mesh headers and sizes (issue 13 item 3)
        {"urdf origin huge",
         plan(urdfScene("u-orig", replaced(kTwoJointUrdf, "<origin xyz=\"1 0 0\"/>", "<origin xyz=\"1e300 0 0\"/>"))),
         {"u-orig.urdf:5: joint \"j2\" <origin> xyz[0]: must be a finite number of magnitude at most 1000000 m, got "
          "1e+300"}},
        {"urdf origin rpy NaN",
         plan(urdfScene("u-rpy",
                        replaced(kTwoJointUrdf, "<origin xyz=\"1 0 0\"/>", "<origin xyz=\"1 0 0\" rpy=\"0 nan 0\"/>"))),
         {"u-rpy.urdf:5: joint \"j2\" <origin> rpy[1]: must be a finite number of magnitude at most 1000000 rad, got "
          "nan"}},
        {"urdf origin not a number",
         plan(urdfScene("u-nan", replaced(kTwoJointUrdf, "<origin xyz=\"1 0 0\"/>", "<origin xyz=\"1 0 zero\"/>"))),
         {"u-nan.urdf:5: joint \"j2\" <origin> xyz: expected 3 numbers, got \"1 0 zero\""}},
        {"urdf axis zero",
         plan(urdfScene("u-axis0", replaced(kTwoJointUrdf, "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"0 0 0\"/>"))),
         {"u-axis0.urdf:3: joint \"j1\" <axis> xyz: the axis has zero length, got \"0 0 0\""}},
        {"urdf axis overflowing",
         plan(urdfScene("u-axisbig", replaced(kTwoJointUrdf, "<axis xyz=\"0 0 1\"/>", "<axis xyz=\"1e200 0 0\"/>"))),
         {"u-axisbig.urdf:3: joint \"j1\" <axis> xyz[0]: must be a finite number of magnitude at most 1000000, got "
          "1e+200"}},
        {"urdf limit infinite",
         plan(urdfScene("u-liminf", replaced(kTwoJointUrdf, "lower=\"-3\"", "lower=\"-1e400\""))),
         {"u-liminf.urdf:3: joint \"j1\" <limit> lower: must be a finite number of magnitude at most 1000000 (rad or "
          "m), got -inf"}},
        {"urdf velocity NaN",
         plan(urdfScene("u-vel", replaced(kTwoJointUrdf, "velocity=\"1\"", "velocity=\"nan\""))),
         {"u-vel.urdf:3: joint \"j1\" <limit> velocity: must be a finite number >= 0, got nan"}},
        // ---- issue 27: xacro files, allowed contacts
        {"urdf a xacro file by its name",
         plan(file("u-xname.yaml", "arm: {type: urdf, urdf: " + file("u-xname.urdf.xacro", kTwoJointUrdf) +
                                       ", base_link: base_link, tip_link: tool}\n"
                                       "task_grid: {center: [0, 0], cells: [8, 8], cell_size: 0.5}\n"
                                       "graph: {type: lattice, steps: 9}\nstart: [0, 0]\n")),
         {"u-xname.urdf.xacro: this is a xacro file (its name ends in .xacro), not a URDF: expand it first with "
          "ROS's xacro tool, `xacro u-xname.urdf.xacro > u-xname.urdf`"}},
        {"urdf a xacro file by its elements",
         plan(
             urdfScene("u-xacro", replaced(kTwoJointUrdf, " <link name=\"base_link\"/>\n",
                                           " <xacro:include filename=\"arm.xacro\"/>\n <link name=\"base_link\"/>\n"))),
         {"u-xacro.urdf:2: this is a xacro file (it has a <xacro:include> element), not a URDF",
          "`xacro u-xacro.urdf > u-xacro-expanded.urdf`"}},
        {"allowed contact of an unknown link",
         plan(scene("ac-link", "goal:", "allowed_contacts: [[link9, block]]\ngoal:")),
         {"allowed_contacts[0][0]: no link \"link9\" on the arm (its links: link1, link2)"}},
        {"allowed contact with an unknown object",
         plan(scene("ac-object", "goal:", "allowed_contacts: [[link1, blok]]\ngoal:")),
         {"allowed_contacts[0][1]: no obstacle named \"blok\" in the scene (its obstacles: block)"}},
        {"urdf box huge",
         plan(
             urdfScene("u-box", replaced(kTwoJointUrdf, "<box size=\"1 0.1 0.1\"/>", "<box size=\"1e308 0.1 0.1\"/>"))),
         {"u-box.urdf:4: link \"l1\" <collision> <box> size[0]: must be a positive number of at most 10000 m, got "
          "1e+308"}},
        {"urdf box zero",
         plan(urdfScene("u-box0", replaced(kTwoJointUrdf, "<box size=\"1 0.1 0.1\"/>", "<box size=\"1 0 0.1\"/>"))),
         {"u-box0.urdf:4: link \"l1\" <collision> <box> size[1]: must be a positive number of at most 10000 m, got 0"}},
        {"urdf cylinder radius NaN",
         plan(urdfScene(
             "u-cyl", replaced(kTwoJointUrdf, "<box size=\"1 0.1 0.1\"/>", "<cylinder radius=\"nan\" length=\"1\"/>"))),
         {"u-cyl.urdf:4: link \"l1\" <collision> <cylinder> radius: must be a positive number of at most 10000 m, "
          "got nan"}},
        {"urdf mesh scale huge",
         plan(urdfScene("u-scale", replaced(kTwoJointUrdf, "<box size=\"1 0.1 0.1\"/>",
                                            "<mesh filename=\"m.stl\" scale=\"1 1e308 1\"/>"))),
         {"u-scale.urdf:4: link \"l1\" <collision> <mesh> scale[1]: must be a positive number of at most 1000000, got "
          "1e+308"}},
        {"mesh PLY vertex count huge",
         plan(meshScene("m-ply", file("m-ply.ply",
                                      "ply\nformat ascii 1.0\nelement vertex 1000000000\n"
                                      "property float x\nproperty float y\nproperty float z\n"
                                      "element face 1\nproperty list uchar int vertex_indices\n"
                                      "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"))),
         {"m-ply.ply\": the PLY header declares 1000000000 \"vertex\" elements of at least 6 bytes each, more than "
          "the file holds (26 bytes after the header, 189 in all)"}},
        {"mesh binary PLY face count huge",
         plan(meshScene("m-bply", file("m-bply.ply",
                                       "ply\nformat binary_little_endian 1.0\nelement vertex 3\n"
                                       "property float x\nproperty float y\nproperty float z\n"
                                       "element face 4000000000\n"
                                       "property list uchar int vertex_indices\nend_header\n" +
                                           std::string(49, '\0')))),
         {"m-bply.ply\": the PLY header declares 4000000000 \"face\" elements of at least 1 byte each, more than "
          "the file holds (49 bytes after the header"}},
        {"mesh STL triangle count huge",
         plan(meshScene("m-stl", file("m-stl.stl", std::string(80, 'x') + std::string("\xff\xff\xff\x7f", 4)))),
         {"m-stl.stl\": the binary STL header declares 2147483647 triangles (84 + 50 bytes each = 107374182434 "
          "bytes), but the file has 84 bytes"}},
        {"mesh file too large",
         plan(meshScene("m-big", sparseFile("m-big.stl", (std::uintmax_t{64} << 20) + 1))),
         {"m-big.stl\": file is 67108865 bytes, more than the 64 MiB a mesh file may have"}},
        // ---- step 17 (issue 30): every refusal an exit 2, items 4 and 7
        {"urdf mesh a symlink loop",
         urdfMesh("u-loop", loopA.string()),
         {"u-loop.urdf:4: link \"l1\": mesh file", "loop-a.stl", "Too many levels of symbolic links"}},
        {"urdf mesh a symlink loop via package://",
         urdfMesh("u-pkgloop", "package://pkgloop/m.stl"),
         {"package://pkgloop/m.stl", "Too many levels of symbolic links"}},
        {"urdf package ..", urdfMesh("u-dotdot", "package://../x.stl"), {"package://../x.stl", "no package name"}},
        {"urdf package .. alone", urdfMesh("u-dotdot2", "package://.."), {"package://..", "malformed mesh URI"}},
        {"urdf link with two parents (second sorts first)",
         plan(urdfScene("u-parents-a", secondParent("a_extra"))),
         {"u-parents-a.urdf:7: joint \"a_extra\": link \"l1\" already has the parent joint \"j1\""}},
        {"urdf link with two parents (second sorts last)",
         plan(urdfScene("u-parents-z", secondParent("z_extra"))),
         {"u-parents-z.urdf:7: joint \"z_extra\": link \"l1\" already has the parent joint \"j1\""}},
        {"mesh STL NaN vertex in a later facet",
         plan(meshScene("m-nan", std::string(SENSORPLAN_SOURCE_DIR) + "/tests/data/meshes/nan-later-facet.stl")),
         {"nan-later-facet.stl", "vertex 8 of mesh 0 is not finite"}},
        {"task grid beyond a problem's cells",
         plan(scene("hugegrid", "cells: [20, 20]", "cells: [8192, 8192]")),
         {"task_grid.cells", "67108864 task cells, more than the 16777216"}},
        {"joint limits whose extent overflows",
         plan(scene("limhuge", "limits: [-2.0944, 2.0944]", "limits: [-1e308, 1e308]")),
         {"limits[0]: must be a number of magnitude at most 10000 (rad or m), got -1e+308"}},
        {"scene !!str number",
         plan(scene("strtag", "{length: 5,", "{length: !!str 5,")),
         {"length: expected a number, got the string \"5\""}},
        {"scene unknown YAML tag", plan(scene("footag", "{length: 5,", "{length: !foo 5,")), {"unsupported YAML tag"}},
        // ---- step 17 (issue 30) item 5: refused up front when the estimate exceeds --memory
        {"grid run beyond --memory",
         grid(file(
                  "big.map", "type octile\nheight 1024\nwidth 1024\nmap\n" +
                                 [] {
                                     std::string rows;
                                     for (int y = 0; y < 1024; ++y) rows += std::string(1024, '.') + "\n";
                                     return rows;
                                 }()),
              {"--memory", "64"}),
         {"--memory 64: osp on ", "big.map (1048576 cells) would need about", "more than the budget of 64 MiB"}},
        {"scene run beyond --memory",
         {"plan", "--scene", scene("memlat", "graph: {type: sheets}", "graph: {type: lattice, steps: [300, 300]}"),
          "--memory", "64"},
         {"--memory 64: ", "memlat.yaml (90000 vertices, 400 task cells) would need about",
          "more than the budget of 64 MiB"}},
        {"--memory too small", grid(map, {"--memory", "10"}), {"--memory", "not in range 64"}},
        // ---- issue 27 items 3 and 4: tools, pose goals, SRDF named states
        {"tool on an unknown link",
         plan(toolScene("t-link", "tool: {link: l9, geometry: [{type: sphere, radius: 0.1}]}")),
         {"t-link.yaml:1: arm.tool.link: no link \"l9\" on the chain from base_link to tool (its links: base_link, "
          "l1, tool)"}},
        {"tool tip on a link that is not the last",
         plan(toolScene("t-tip", "tool: {link: l1, tip: [0, 0, 0.1]}")),
         {"arm.tool.tip: the tip is the task point, which moves with the chain's last joint; link \"l1\" does not"}},
        {"goal position tolerance negative",
         plan(toolScene("g-pos", "", "goal: {point: [1, 0], tolerance: {position: -0.1}}\n")),
         {"g-pos.yaml:5: goal.tolerance.position: must be a positive number of at most 10000 m, got -0.1"}},
        {"goal angle tolerance NaN",
         plan(toolScene("g-nan", "",
                        "goal: {point: [1, 0], orientation: {axis: [0, 0, 1]}, tolerance: {angle: .nan}}\n")),
         {"g-nan.yaml:5: goal.tolerance.angle: must be between 0 and 3.141592654 rad, got nan"}},
        {"goal angle tolerance negative",
         plan(toolScene("g-neg", "",
                        "goal: {point: [1, 0], orientation: {axis: [0, 0, 1]}, tolerance: {angle: -0.1}}\n")),
         {"g-neg.yaml:5: goal.tolerance.angle: must be between 0 and 3.141592654 rad, got -0.1"}},
        {"goal orientation without an angle",
         plan(toolScene("g-noangle", "", "goal: {point: [1, 0], orientation: {axis: [0, 0, 1]}}\n")),
         {"g-noangle.yaml:5: goal.tolerance.angle: missing required field (the angle, rad"}},
        {"goal axis zero",
         plan(toolScene("g-axis0", "",
                        "goal: {point: [1, 0], orientation: {axis: [0, 0, 0]}, tolerance: {angle: 0.1}}\n")),
         {"g-axis0.yaml:5: goal.orientation.axis: the axis has zero length, got [0, 0, 0]"}},
        {"goal orientation out of reach",
         plan(toolScene("g-reach", "",
                        "goal: {point: [1, 0], orientation: {axis: [1, 0, 0]}, tolerance: {angle: 0.1}}\n")),
         {"g-reach.yaml:5: goal.orientation: ",
          "but none within 0.1 rad of the orientation (the nearest is 1.571 rad off)"}},
        {"cover axis zero",
         plan(toolScene("c-axis0", "", "cover: {orientation: {axis: [0, 0, 0]}, tolerance: {angle: 0.1}}\n")),
         {"c-axis0.yaml:5: cover.orientation.axis: the axis has zero length, got [0, 0, 0]"}},
        {"start an unknown SRDF state",
         plan(toolScene("s-state",
                        "srdf: " + file("s-state.srdf",
                                        "<robot name=\"r\">\n <group_state name=\"ready\" "
                                        "group=\"arm\"><joint name=\"j1\" value=\"0\"/><joint "
                                        "name=\"j2\" value=\"1\"/></group_state>\n</robot>\n"),
                        "", "rady")),
         {"s-state.yaml:4: start: no SRDF state \"rady\" in ", "s-state.srdf (its group states: ready)"}},
        {"start a state without an SRDF",
         plan(toolScene("s-nosrdf", "", "", "ready")),
         {"s-nosrdf.yaml:4: start: \"ready\" is no joint list; a named state (an SRDF <group_state>) needs arm.srdf"}},
        // ---- end of harden block
        // ---- time budgets and other options
        {"time zero", {"plan", "--scene", "2link-boxes", "--planner", "RRTConnect", "--time", "0"}, {"--time"}},
        {"time negative", {"plan", "--scene", "2link-boxes", "--planner", "RRTConnect", "--time", "-1"}, {"--time"}},
        {"time infinite", {"plan", "--scene", "2link-boxes", "--planner", "RRTConnect", "--time", "inf"}, {"--time"}},
        {"time NaN", {"plan", "--scene", "2link-boxes", "--planner", "RRTConnect", "--time", "nan"}, {"--time"}},
        {"time 1e10",
         {"plan", "--scene", "2link-boxes", "--planner", "RRTConnect", "--time", "1e10"},
         {"--time", "at most 1000000"}},
        {"time NaN for OSP",
         {"plan", "--scene", "2link-boxes", "--planner", "OSP", "--time", "nan"},
         {"--time nan: must be a positive number of seconds, at most 1000000"}},
        {"cover time negative",
         {"cover", "--scene", "2link-boxes", "--time", "-1"},
         {"--time -1: must be a positive number of seconds, at most 1000000"}},
        {"cover time infinite",
         {"cover", "--scene", "2link-boxes", "--time", "inf"},
         {"--time inf: must be a positive number of seconds, at most 1000000"}},
        {"unknown planner", {"plan", "--scene", "2link-boxes", "--planner", "Dijkstra"}, {"Dijkstra"}},
        {"cover-goal planner for plan",
         {"plan", "--scene", "2link-boxes", "--planner", "pdfs-forget"},
         {"--planner \"pdfs-forget\": PDFS-FORGET is a cover-goal planner: it runs with `sensorplan cover`; "
          "accepted by plan: OSP, "}},
        {"find-goal planner for cover",
         {"cover", "--scene", "2link-boxes", "--planner", "RRT"},
         {"--planner \"RRT\": RRT is a find-goal planner: it runs with `sensorplan plan`; accepted by cover: OSP, "}},
        {"unknown bundled scene", {"plan", "--scene", "no-such-scene"}, {"no-such-scene", "bundled"}},
        {"benchmark zero runs",
         {"benchmark", "--scene", "2link-boxes", "--planners", "OSP", "--runs", "0", "--log",
          (dir() / "b.log").string()},
         {"--runs"}},
        {"benchmark log a folder",
         {"benchmark", "--scene", "2link-boxes", "--planners", "OSP", "--runs", "1", "--time", "1", "--log",
          dir().string()},
         {"--log", "is a folder"}},
        {"benchmark memory infinite",
         {"benchmark", "--scene", "2link-boxes", "--planners", "OSP", "--runs", "1", "--memory", "inf", "--log",
          (dir() / "b.log").string()},
         {"--memory inf: must be a positive, finite number of MB"}},
        {"benchmark unknown planner",
         {"benchmark", "--scene", "2link-boxes", "--planners", "OSP,Dijkstra", "--log", (dir() / "b.log").string()},
         {"--planners \"OSP,Dijkstra\": unknown planner 'Dijkstra' (known: OSP, "}},
        {"reproduce unknown figure", {"reproduce", "--figure", "9-9"}, {"9-9"}},
        {"reproduce zero trials", {"reproduce", "--trials", "0"}, {"--trials"}},
        {"reproduce seed overflow",
         {"reproduce", "--seed", "18446744073709551616"},
         {"--seed \"18446744073709551616\": expected an integer"}},
        {"reproduce too many threads", {"reproduce", "--threads", "257"}, {"--threads \"257\": expected an integer"}},
        {"no subcommand", {}, {"subcommand"}},
        {"unknown subcommand", {"fly"}, {"fly"}},
    };
    if (::geteuid() != 0) r.push_back({"map unreadable", grid(unreadable), {"unreadable.map", "ermission"}});
    return r;
}

/// The message of a row as docs/ERRORS.md shows it: the scratch folder as DIR, one line.
std::string shown(std::string text) {
    for (std::size_t at; (at = text.find(dir().string())) != std::string::npos;)
        text.replace(at, dir().string().size(), "DIR");
    const std::string source = SENSORPLAN_SOURCE_DIR;
    for (std::size_t at; (at = text.find(source)) != std::string::npos;) text.replace(at, source.size(), "SRC");
    while (!text.empty() && text.back() == '\n') text.pop_back();
    for (char& c : text)
        if (c == '\n') c = ' ';
    for (std::size_t at; (at = text.find('|')) != std::string::npos;) text.replace(at, 1, "\\|");
    return text;
}

// Setup: every row of the matrix run through the CLI, each under a 30 s timeout (or the row's own).
// Expect exit 2, nothing on stdout, no "internal error", each of the row's words in the message, no
// row still running at its timeout, and no process above 4 GB resident. With SENSORPLAN_ERRORS_MD=FILE the
// rows and the messages they gave are written to FILE as a Markdown table (docs/ERRORS.md).
GTEST_TEST(BadInputMatrix, EveryRowIsRefusedWithExitTwoAndItsMessage) {
    const std::vector<Row> matrix = rows();
    ASSERT_GE(matrix.size(), 60u);
    std::vector<std::string> messages(matrix.size());
    sensorplan::testing::forEachCase(matrix.size(), [&](std::size_t i) {
        const Row& row = matrix[i];
        // coreutils' timeout: a row that hangs ends after its timeout with exit 124 (killed 5 s later).
        const auto run = runCli(row.args, "timeout -k 5 " + std::to_string(row.timeoutSeconds));
        messages[i] = run.err;
        EXPECT_NE(run.exitCode, 124) << row.name << ": still running after " << row.timeoutSeconds << " s";
        EXPECT_EQ(run.exitCode, 2) << row.name << ": " << run.err;
        EXPECT_TRUE(run.out.empty()) << row.name << ": stdout: " << run.out.substr(0, 300);
        EXPECT_EQ(run.err.find("internal error"), std::string::npos) << row.name << ": " << run.err;
        for (const std::string& w : row.words)
            EXPECT_NE(run.err.find(w), std::string::npos) << row.name << ": no \"" << w << "\" in: " << run.err;
    });
    // The largest resident set of any process this test started and waited for (every row's CLI
    // and the shells and timeouts around them; Linux gives ru_maxrss in kB).
    rusage children{};
    ASSERT_EQ(getrusage(RUSAGE_CHILDREN, &children), 0);
    EXPECT_LT(children.ru_maxrss, 4L << 20)
        << "a row's process used more than 4 GB (peak " << children.ru_maxrss << " kB)";
    EXPECT_GT(children.ru_maxrss, 0L);
    if (const char* md = std::getenv("SENSORPLAN_ERRORS_MD"); md != nullptr && *md != '\0') {
        std::ofstream out(md);
        out << "| input | command | message (exit 2) |\n|---|---|---|\n";
        for (std::size_t i = 0; i < matrix.size(); ++i) {
            std::string command = "sensorplan";
            for (const std::string& a : matrix[i].args) command += " " + a;
            out << "| " << matrix[i].name << " | `" << shown(command).substr(0, 160) << "` | " << shown(messages[i])
                << " |\n";
        }
    }
}

}  // namespace
