// .bioMod models as salto bodies: the six shared acrobatics models load and weigh what their
// files say, their mass properties equal a brute-force composition of the files' transforms
// (reflections and all), the axis options orient them, numbers are expressions, massless joint
// segments merge, bad models are refused with their line and key, and the writer's models read
// back to the same body.
#include "salto/io/biomod.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cstdlib>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "salto/mass_properties.hpp"
#include "salto/presets/human.hpp"
#include "salto/presets/one_arm_diver.hpp"

namespace salto::io {
namespace {

// The reader only permutes and negates components and composes a few rotations, and the brute
// force composes the same numbers in another order: they agree to rounding, ~1e-16 relative.
constexpr double kExact = 1e-12;  // relative to the whole-body inertia; m for centres of mass
// A mass is a plain sum of the file's masses, a dozen terms.
constexpr double kMassTolerance = 1e-14;  // relative
// Random shapes span well beyond a joint's range, so every sign of every term is exercised.
constexpr double kAngleRange = 2.0;  // rad

std::string ModelPath(const std::string& file) {
  return SALTO_SOURCE_DIR "/../shared/data/biomod/" + file;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// ---------------------------------------------------------------------------------------------
// An independent reader of the models as written: whitespace words, // and /* */ comments, the
// keys the test models use, plain numbers (strtod). It shares nothing with the reader under
// test but the file.

struct FileSegment {
  std::string name, parent;  // parent empty for the world
  Eigen::Matrix4d rt = Eigen::Matrix4d::Identity();
  std::string rotations;  // as written, lower case, or q
  double mass = 1e-8;     // biorbd's default
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  int dofs = 0;
};

Eigen::Matrix3d Elementary(char axis, double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  if (axis == 'x') R << 1, 0, 0, 0, c, -s, 0, s, c;
  if (axis == 'y') R << c, 0, s, 0, 1, 0, -s, 0, c;
  if (axis == 'z') R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

std::vector<FileSegment> ReadAsWritten(const std::string& text) {
  std::vector<std::string> w;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    if (word.rfind("//", 0) == 0) {
      std::getline(in, word);
    } else if (word.rfind("/*", 0) == 0) {
      while (word.find("*/") == std::string::npos && in >> word) {
      }
    } else {
      w.push_back(word);
    }
  }
  auto lower = [](std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  size_t i = 0;
  auto number = [&]() {
    const std::string& s = w.at(i++);
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    EXPECT_EQ(*end, '\0') << s;
    return x;
  };
  std::vector<FileSegment> out;
  int version = 4;
  while (i < w.size()) {
    const std::string k = lower(w[i++]);
    if (k == "version") {
      version = std::stoi(w.at(i++));
    } else if (k == "gravity") {
      i += 3;
    } else if (k == "root_actuated" || k == "external_forces") {
      i += 1;
    } else if (k == "marker") {
      while (lower(w.at(i++)) != "endmarker") {
      }
    } else if (k == "segment") {
      FileSegment s;
      s.name = w.at(i++);
      bool matrix = version < 3;
      std::string translations;
      while (true) {
        const std::string p = lower(w.at(i++));
        if (p == "endsegment") break;
        if (p == "parent") {
          s.parent = w.at(i++);
          if (lower(s.parent) == "root" || lower(s.parent) == "base") s.parent.clear();
        } else if (p == "rtinmatrix") {
          matrix = w.at(i++) == "1";
        } else if (p == "rt" && matrix) {
          for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c) s.rt(r, c) = number();
        } else if (p == "rt") {
          const double a[3] = {number(), number(), number()};
          const std::string seq = lower(w.at(i++));
          Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
          for (int k = 0; k < 3; ++k) R = R * Elementary(seq[k], a[k]);
          s.rt.topLeftCorner<3, 3>() = R;
          for (int k = 0; k < 3; ++k) s.rt(k, 3) = number();
        } else if (p == "translations") {
          translations = lower(w.at(i++));
        } else if (p == "rotations") {
          s.rotations = lower(w.at(i++));
        } else if (p == "rangesq" || p == "ranges") {
          i += 2 * (translations.size() + (s.rotations == "q" ? 4 : s.rotations.size()));
        } else if (p == "mass") {
          s.mass = number();
        } else if (p == "com") {
          for (int k = 0; k < 3; ++k) s.com(k) = number();
        } else if (p == "inertia") {
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) s.inertia(r, c) = number();
        } else if (p == "inertia_xxyyzz") {
          for (int k = 0; k < 3; ++k) s.inertia(k, k) = number();
        } else if (p == "meshfile") {
          i += 1;
        } else if (p == "meshscale" || p == "meshcolor") {
          i += 3;
        } else if (p == "meshrt") {
          i += 7;
        } else {
          ADD_FAILURE() << "the test reader does not know " << p;
        }
      }
      s.dofs = static_cast<int>(translations.size() + s.rotations.size());
      out.push_back(s);
    } else {
      ADD_FAILURE() << "the test reader does not know " << k;
    }
  }
  return out;
}

// M (salto <- model) written out: rows forward, left, up.
Eigen::Matrix3d AxesOf(const BiomodOptions& o) {
  auto axis = [](const std::string& s) {
    Eigen::Vector3d a = Eigen::Vector3d::Zero();
    a(s.back() - 'x') = s[0] == '-' ? -1 : 1;
    return a;
  };
  Eigen::Matrix3d M;
  M.row(0) = axis(o.forward);
  M.row(1) = axis(o.left);
  M.row(2) = axis(o.forward).cross(axis(o.left));
  return M;
}

struct Brute {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();  // salto axes, root frame
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();    // about the CoM, salto axes
};

// Mass properties by composing the file's 4x4 transforms as written from the root down
// (T_child = T_parent RT Rot(axis 1, q1) Rot(axis 2, q2) ..., reflections included), summing
// every segment's inertia in the root's model frame, then rotating by M. `q` maps biorbd's
// degree-of-freedom names to angles (rad); missing names are 0.
Brute BruteForce(const std::vector<FileSegment>& file, const std::string& root,
                 const std::map<std::string, double>& q, const Eigen::Matrix3d& M) {
  std::map<std::string, Eigen::Matrix4d> T;
  std::vector<std::pair<const FileSegment*, Eigen::Matrix4d>> kept;
  for (const auto& s : file) {
    Eigen::Matrix4d t;
    if (s.name == root) {
      t.setIdentity();
    } else if (!s.parent.empty() && T.count(s.parent)) {
      t = T[s.parent] * s.rt;
      for (char c : s.rotations) {
        const auto it = q.find(s.name + "_Rot" + static_cast<char>(std::toupper(c)));
        Eigen::Matrix4d r = Eigen::Matrix4d::Identity();
        r.topLeftCorner<3, 3>() = Elementary(c, it == q.end() ? 0.0 : it->second);
        t = t * r;
      }
    } else {
      continue;
    }
    T[s.name] = t;
    kept.push_back({&s, t});
  }
  Brute b;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (const auto& [s, t] : kept) {
    b.mass += s->mass;
    first += s->mass * (t.topLeftCorner<3, 3>() * s->com + t.topRightCorner<3, 1>());
  }
  const Eigen::Vector3d c = first / b.mass;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (const auto& [s, t] : kept) {
    const Eigen::Matrix3d R = t.topLeftCorner<3, 3>();
    const Eigen::Vector3d r = R * s->com + t.topRightCorner<3, 1>() - c;
    I += R * s->inertia * R.transpose() +
         s->mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  b.com = M * c;
  b.I = M * I * M.transpose();
  return b;
}

MassProperties At(const BodyModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qdot) {
  Workspace ws(model);
  return ComputeMassProperties(model, q.data(), qdot.data(), &ws);
}

MassProperties AtRest(const BodyModel& model, const Eigen::VectorXd& q) {
  return At(model, q, Eigen::VectorXd::Zero(model.num_coordinates()));
}

// The salto body's mass properties equal the brute force at q = 0 and at random shapes.
void ExpectBruteForce(const BiomodBody& b, const std::string& text, const std::string& root,
                      const BiomodOptions& options, std::mt19937_64& rng, int shapes = 6) {
  const BodyModel model = BodyModel::Build(b.segments);
  const auto file = ReadAsWritten(text);
  std::uniform_real_distribution<double> angle(-kAngleRange, kAngleRange);
  for (int trial = 0; trial < shapes; ++trial) {
    std::map<std::string, double> by_name;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_coordinates());
    for (int c = 0; c < model.num_coordinates() && trial > 0; ++c) {
      q(c) = angle(rng);
      by_name[model.coordinate(c).name] = q(c);
    }
    const Brute brute = BruteForce(file, root, by_name, AxesOf(options));
    const MassProperties mp = AtRest(model, q);
    EXPECT_NEAR(mp.mass, brute.mass, kMassTolerance * brute.mass);
    EXPECT_LT((mp.p_BoCm_B - brute.com).norm(), kExact) << "shape " << trial;
    EXPECT_LT((mp.I_Cm_B - brute.I).norm(), kExact * brute.I.norm()) << "shape " << trial << "\n"
                                                                     << mp.I_Cm_B << "\n"
                                                                     << brute.I;
  }
}

bool AnyNote(const BiomodBody& b, const std::string& phrase) {
  for (const auto& n : b.notes)
    if (n.find(phrase) != std::string::npos) return true;
  return false;
}

std::vector<std::string> CoordinateNames(const BodyModel& model) {
  std::vector<std::string> names;
  for (const auto& c : model.coordinates()) names.push_back(c.name);
  std::sort(names.begin(), names.end());
  return names;
}

// ---------------------------------------------------------------------------------------------
// The six shared models.

struct SharedModel {
  std::string file;
  BiomodOptions options;
  std::string root;
  int segments;
  std::vector<std::string> coordinates;  // sorted
  std::vector<std::string> note_phrases;
};

const BiomodOptions kJeCh{"y", "-x"};

std::vector<SharedModel> SharedModels() {
  return {
      {"bioptim_straight_barani_with_spine.bioMod",
       {},
       "Pelvis",
       16,
       {"LeftUpperArm_RotY", "LeftUpperArm_RotZ", "Nipple_RotX", "Nipple_RotY", "Nipple_RotZ",
        "Rib_RotX", "Rib_RotY", "Rib_RotZ", "RightUpperArm_RotY", "RightUpperArm_RotZ",
        "Shoulder_RotX", "Shoulder_RotY", "Shoulder_RotZ", "Stomach_RotX", "Stomach_RotY",
        "Stomach_RotZ"},
       {"Pelvis_TransX", "free flight"}},
      {"bioptim_pike_double_full_with_vision.bioMod",
       {},
       "Pelvis",
       13,
       {"Eyes_RotX", "Eyes_RotZ", "Head_RotX", "Head_RotZ", "LeftForearm_RotX", "LeftForearm_RotZ",
        "LeftUpperArm_RotY", "LeftUpperArm_RotZ", "RightForearm_RotX", "RightForearm_RotZ",
        "RightUpperArm_RotY", "RightUpperArm_RotZ", "UpperLegs_RotX", "UpperLegs_RotY"},
       {"Trampo_bed", "fixed to the world", "markers ignored"}},
      {"bioptim_SoMe_42_with_visual_criteria.bioMod",
       {},
       "Pelvis",
       13,
       {"Eyes_RotX", "Eyes_RotZ", "Head_RotX", "Head_RotZ", "LeftUpperArm_RotY",
        "LeftUpperArm_RotZ", "RightUpperArm_RotY", "RightUpperArm_RotZ"},
       {"Trampo_bed", "markers ignored", "ranges", "expressions", "6 decimals"}},
      {"AnthropoImpactOnTech_Athlete_01.bioMod",
       {},
       "Pelvis",
       12,
       {"LeftForearm_RotX", "LeftForearm_RotZ", "LeftUpperArm_RotY", "LeftUpperArm_RotZ",
        "RightForearm_RotX", "RightForearm_RotZ", "RightUpperArm_RotY", "RightUpperArm_RotZ",
        "Thighs_RotX", "Thighs_RotY"},
       {"7 markers ignored", "meshes of 12 segments", "expressions"}},
      {"BioptimPaperExamples_JeChMesh_8DoF.bioMod",
       kJeCh,
       "PelvisRot",
       17,
       {"BrasD_RotY", "BrasG_RotY"},
       {"JambeD", "JambeG", "reflection", "1 marker ignored"}},
      {"BioptimPaperExamples_JeChMesh_RootQuat.bioMod",
       kJeCh,
       "PelvisRot",
       17,
       {"BrasD_RotY", "BrasG_RotY"},
       {"PelvisTrans", "quaternion", "dropped", "reflection"}},
  };
}

TEST(Biomod, SharedModelsLoadAndBuild) {
  for (const auto& m : SharedModels()) {
    SCOPED_TRACE(m.file);
    const BiomodBody b = LoadBiomod(ModelPath(m.file), m.options);
    const BodyModel model = BodyModel::Build(b.segments);
    EXPECT_EQ(model.num_segments(), m.segments);
    EXPECT_EQ(model.segment(0).name, m.root);
    EXPECT_EQ(CoordinateNames(model), m.coordinates);
    for (const auto& phrase : m.note_phrases)
      EXPECT_TRUE(AnyNote(b, phrase)) << "no note says '" << phrase << "'";
    for (const auto& note : b.notes) EXPECT_EQ(note.find('\n'), std::string::npos) << note;
    // the whole-body mass and principal moments at q = 0, for the record
    const MassProperties mp = AtRest(model, Eigen::VectorXd::Zero(model.num_coordinates()));
    const Eigen::Vector3d J =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(mp.I_Cm_B).eigenvalues();
    RecordProperty(m.file, fmt::format("mass {} kg, principal moments {:.6g} {:.6g} {:.6g} kg m^2",
                                       mp.mass, J(0), J(1), J(2)));
  }
}

TEST(Biomod, SharedModelsWeighTheirFilesMasses) {
  for (const auto& m : SharedModels()) {
    SCOPED_TRACE(m.file);
    const std::string text = ReadText(ModelPath(m.file));
    const BodyModel model = BodyModel::Build(ParseBiomod(text, m.file, m.options).segments);
    // every segment on the root's side of the tree, nothing fixed to the world or above it
    std::map<std::string, bool> kept;
    double mass = 0;
    for (const auto& s : ReadAsWritten(text)) {
      kept[s.name] = s.name == m.root || (!s.parent.empty() && kept[s.parent]);
      if (kept[s.name]) mass += s.mass;
    }
    EXPECT_NEAR(model.total_mass(), mass, kMassTolerance * mass);
  }
}

TEST(Biomod, SharedModelsEqualBruteForceComposition) {
  std::mt19937_64 rng(20260101);
  for (const auto& m : SharedModels()) {
    SCOPED_TRACE(m.file);
    const std::string text = ReadText(ModelPath(m.file));
    ExpectBruteForce(ParseBiomod(text, m.file, m.options), text, m.root, m.options, rng);
    // and in other model axes (any valid pair), the same body turned
    const BiomodOptions other{"z", "y"};
    ExpectBruteForce(ParseBiomod(text, m.file, other), text, m.root, other, rng, 2);
  }
}

// Centre of mass of segment `name` in B at q = 0.
Eigen::Vector3d SegmentCom(const BodyModel& model, const std::string& name) {
  Workspace ws(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.num_coordinates());
  ComputeSegmentKinematics(model, q.data(), q.data(), &ws);
  const int i = model.FindSegment(name);
  EXPECT_GE(i, 0) << name;
  return ws.p_BoScm_B[i];
}

TEST(Biomod, AxisOptionsPutTheRightArmAtMinusY) {
  // the JeCh models: x to the right, y forward
  const BodyModel jech = BodyModel::Build(
      LoadBiomod(ModelPath("BioptimPaperExamples_JeChMesh_8DoF.bioMod"), kJeCh).segments);
  EXPECT_LT(SegmentCom(jech, "BrasD").y(), -0.1);  // D: droite, right
  EXPECT_GT(SegmentCom(jech, "BrasG").y(), 0.1);   // G: gauche, left
  EXPECT_GT(SegmentCom(jech, "Tete").z(), 0.4);
  // read with the bioptim defaults, the same file has its right arm on the left
  const BodyModel wrong =
      BodyModel::Build(LoadBiomod(ModelPath("BioptimPaperExamples_JeChMesh_8DoF.bioMod")).segments);
  EXPECT_GT(SegmentCom(wrong, "BrasD").y(), 0.1);
  // the bioptim models by default: x left, y backward
  const BodyModel barani =
      BodyModel::Build(LoadBiomod(ModelPath("bioptim_straight_barani_with_spine.bioMod")).segments);
  EXPECT_LT(SegmentCom(barani, "RightUpperArm").y(), -0.1);
  EXPECT_GT(SegmentCom(barani, "LeftUpperArm").y(), 0.1);
  EXPECT_GT(SegmentCom(barani, "Head").z(), 0.4);
}

TEST(Biomod, InvalidAxisOptionsAreRefused) {
  const std::string text = ReadText(ModelPath("bioptim_straight_barani_with_spine.bioMod"));
  struct Case {
    BiomodOptions options;
    std::string key, phrase;
  };
  for (const Case& c : std::vector<Case>{{{"w", "x"}, "forward", "not a signed axis"},
                                         {{"-y", "+x"}, "left", "not a signed axis"},
                                         {{"x", "-x"}, "left", "not perpendicular"},
                                         {{"z", "z"}, "left", "not perpendicular"}}) {
    try {
      ParseBiomod(text, "m.bioMod", c.options);
      ADD_FAILURE() << c.options.forward << " " << c.options.left << " accepted";
    } catch (const DiveFileError& e) {
      EXPECT_EQ(e.key(), c.key);
      EXPECT_NE(e.problem().find(c.phrase), std::string::npos) << e.what();
    }
    EXPECT_THROW(BiomodText(BodyModel::Build(OneArmDiver()), "t", c.options), DiveFileError);
  }
}

// ---------------------------------------------------------------------------------------------
// Numbers, comments, keywords.

TEST(Biomod, NumbersAreExpressionsInFullPrecision) {
  const std::string text = R"(
    VERSION 4
    variables
      $len 0.5   // a variable
      $m 2*3
    EndVariables
    /* a comment over lines,
       with a segment Fake inside */
    Segment Root
      TRANSLATIONS xyz
      Rotations XYZ
      MASS $m
      CoM 0.1+0.2 -3.14/2 (1+2)*0.1
      inertia_xxyyzz 1.5e-3 2E-3 pi/1000
    endsegment
    segment Arm
      parent Root
      RT 0 0 0 xyz $len*2 -$len -(0.25)
      rotations x
      mass 1e-1
      CenterOfMass 2*-0.5 .5 5.
      inertiamatrix 0.01 0 0 0 0.01 0 0 0 0.002
    ENDSEGMENT
  )";
  // identity axes, so the numbers come back as written
  const BiomodBody b = ParseBiomod(text, "e.bioMod", {"x", "y"});
  ASSERT_EQ(b.segments.size(), 2u);
  const SegmentSpec& root = b.segments[0];
  EXPECT_EQ(root.mass, 6.0);
  EXPECT_EQ(root.p_SoScm_S, Eigen::Vector3d(0.1 + 0.2, -3.14 / 2, (1.0 + 2.0) * 0.1));
  EXPECT_EQ(root.I_Scm_S.diagonal(), Eigen::Vector3d(1.5e-3, 2e-3, std::numbers::pi / 1000));
  const SegmentSpec& arm = b.segments[1];
  EXPECT_EQ(arm.p_PoSo_P, Eigen::Vector3d(1.0, -0.5, -0.25));
  EXPECT_EQ(arm.mass, 0.1);
  EXPECT_EQ(arm.p_SoScm_S, Eigen::Vector3d(-1, 0.5, 5));
  ASSERT_EQ(arm.coordinates.size(), 1u);
  EXPECT_EQ(arm.coordinates[0].name, "Arm_RotX");
  // biorbd would round 0.1+0.2, 3.14/2, pi/100, 1.5e-3 ... to 6 decimals: the note says so
  EXPECT_TRUE(AnyNote(b, "6 decimals")) << b.notes.back();
  EXPECT_TRUE(AnyNote(b, "first at line 5"));
  // plain numbers: no such note
  const BiomodBody plain = ParseBiomod(
      "version 4 segment R translations xyz rotations xyz mass 2 inertia_xxyyzz 1 1 1 "
      "endsegment",
      "p.bioMod");
  EXPECT_FALSE(AnyNote(plain, "decimals"));
}

TEST(Biomod, DefaultsOfVersionAndMass) {
  // version 1 and 2 read RT as a matrix, 3 and 4 as Euler angles; a missing mass is 1e-8 kg
  const std::string body =
      "segment R translations xyz rotations xyz mass 2 inertia_xxyyzz 1 1 1 endsegment "
      "segment A parent R rt ";
  const BiomodBody v1 = ParseBiomod(
      "version 1 " + body + "1 0 0 0.5 0 1 0 0 0 0 1 0 0 0 0 1 endsegment", "v1", {"x", "y"});
  EXPECT_EQ(v1.segments[1].p_PoSo_P, Eigen::Vector3d(0.5, 0, 0));
  EXPECT_EQ(v1.segments[1].mass, 1e-8);
  EXPECT_TRUE(AnyNote(v1, "1e-8 kg"));
  const BiomodBody v4 =
      ParseBiomod("version 4 " + body + "0 0 0 xyz 0.5 0 0 endsegment", "v4", {"x", "y"});
  EXPECT_EQ(v4.segments[1].p_PoSo_P, Eigen::Vector3d(0.5, 0, 0));
  // Euler RT: Rx(a) Ry(b) Rz(c) about mobile axes
  const BiomodBody e =
      ParseBiomod("version 4 " + body + "0.3 -0.2 0.1 xyz 0 0 0 endsegment", "e", {"x", "y"});
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                            Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_LT((e.segments[1].R_PJ0 - R).norm(), 1e-15);
}

TEST(Biomod, WorldFixedSegmentsAreLeftOut) {
  // a bed with a frame on it, and the athlete hanging on the bed with an offset
  const BiomodBody b = ParseBiomod(R"(version 4
segment Bed
  rt 0 0 0 xyz 0 0 -1
  mass 200
endsegment
segment Frame
  parent Bed
  mass 50
  inertia_xxyyzz 1 1 1
endsegment
segment Pelvis
  parent Bed
  rt 0.3 0 0 xyz 1 2 3
  translations xyz
  rotations xyz
  mass 10
  com 0 0 0.1
  inertia_xxyyzz 0.1 0.1 0.1
endsegment
segment Thorax
  parent Pelvis
  rt 0 0 0 xyz 0 0 0.2
  rotations x
  mass 20
  inertia_xxyyzz 0.2 0.3 0.2
endsegment
)",
                                   "bed.bioMod");
  const BodyModel model = BodyModel::Build(b.segments);
  EXPECT_EQ(model.num_segments(), 2);
  EXPECT_EQ(model.segment(0).name, "Pelvis");
  EXPECT_EQ(model.total_mass(), 30.0);
  EXPECT_TRUE(AnyNote(b, "segment Bed (line 2) is fixed to the world"));
  EXPECT_TRUE(AnyNote(b, "with the segments on it: Frame"));
  EXPECT_FALSE(AnyNote(b, "Frame, Pelvis"));
  // the root's own RT is dropped: its centre of mass is where the file puts it in its frame
  EXPECT_NEAR(AtRest(model, Eigen::VectorXd::Zero(1)).p_BoCm_B.z(), (10 * 0.1 + 20 * 0.2) / 30,
              kExact);
}

// ---------------------------------------------------------------------------------------------
// Reflections.

// For a reflection D (det -1) and any rotation: D Rot(a, q) D^-1 = Rot(-D a, q).
TEST(Biomod, ReflectionTurnsAnAxisRotationIntoOneAboutMinusDA) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d a = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const double q = g(rng);
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
    for (const Eigen::Matrix3d& D :
         {Eigen::Matrix3d(Eigen::Vector3d(1, 1, -1).asDiagonal()), Eigen::Matrix3d(-R)}) {
      const Eigen::Matrix3d lhs = D * Eigen::AngleAxisd(q, a).toRotationMatrix() * D.inverse();
      const Eigen::Matrix3d rhs = Eigen::AngleAxisd(q, -D * a).toRotationMatrix();
      EXPECT_LT((lhs - rhs).norm(), 1e-14);
      // and not about +D a
      EXPECT_GT((lhs - Eigen::AngleAxisd(q, D * a).toRotationMatrix()).norm(), 1e-3);
    }
  }
}

std::string Matrix4Text(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  std::string s;
  for (int r = 0; r < 3; ++r) s += fmt::format(" {} {} {} {}", R(r, 0), R(r, 1), R(r, 2), p(r));
  return s + " 0 0 0 1";
}

Eigen::Matrix3d RandomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return Eigen::Quaterniond(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
}

TEST(Biomod, ReflectedSegmentsMatchBruteForceComposition) {
  std::mt19937_64 rng(99);
  const Eigen::Matrix3d D = Eigen::Vector3d(1, 1, -1).asDiagonal();
  const Eigen::Matrix3d X = Eigen::Vector3d(-1, 1, 1).asDiagonal();
  const std::string text = fmt::format(
      R"(version 4
segment Trunk
  translations xyz
  rotations xyz
  mass 30
  com 0 0 0.2
  inertia 1 0 0 0 1.2 0 0 0 0.5
endsegment
segment Thigh // a reflection diag(1, 1, -1) with rotations
  parent Trunk
  rtinmatrix 1
  rt {}
  rotations xy
  mass 8
  com 0.01 0.02 0.2
  inertia 0.1 0.005 0.002 0.005 0.12 0.003 0.002 0.003 0.08
endsegment
segment Shank // a proper RT below the reflected frame
  parent Thigh
  rtinmatrix 1
  rt {}
  rotations z
  mass 3
  com 0.02 -0.01 0.15
  inertia 0.04 0.002 0 0.002 0.05 0.001 0 0.001 0.02
endsegment
segment Foot // a general reflection, -R
  parent Shank
  rtinmatrix 1
  rt {}
  rotations yzx
  mass 1
  com 0.05 0.01 -0.02
  inertia 0.004 0 0.0005 0 0.005 0 0.0005 0 0.002
endsegment
segment Toe // a reflection diag(-1, 1, 1) under a reflected chain, no degrees of freedom
  parent Foot
  rtinmatrix 1
  rt {}
  mass 0.2
  com 0.03 0 0.01
  inertia 0.0002 0 0 0 0.0003 0 0 0 0.0002
endsegment
segment Arm // a proper segment beside the reflected chain
  parent Trunk
  rtinmatrix 1
  rt {}
  rotations zx
  mass 4
  com 0 0 -0.3
  inertia 0.05 0 0 0 0.05 0 0 0 0.01
endsegment
)",
      Matrix4Text(D, {0.1, 0, -0.1}), Matrix4Text(RandomRotation(rng), {0.01, 0.02, 0.4}),
      Matrix4Text(-RandomRotation(rng), {0, 0.03, 0.35}), Matrix4Text(X, {0.1, 0, 0.02}),
      Matrix4Text(RandomRotation(rng), {0, 0.2, 0.5}));
  for (const BiomodOptions& o : {BiomodOptions{}, BiomodOptions{"z", "-x"}}) {
    const BiomodBody b = ParseBiomod(text, "r.bioMod", o);
    EXPECT_TRUE(AnyNote(b, "Thigh")) << b.notes[0];
    EXPECT_TRUE(AnyNote(b, "Foot"));
    EXPECT_TRUE(AnyNote(b, "Toe"));
    for (const auto& s : b.segments) EXPECT_GT(s.R_PJ0.determinant(), 0) << s.name;
    ExpectBruteForce(b, text, "Trunk", o, rng, 12);
  }
}

// ---------------------------------------------------------------------------------------------
// Massless segments.

TEST(Biomod, MasslessJointSegmentsMergeIntoTheirChild) {
  std::mt19937_64 rng(3);
  const Eigen::Matrix3d C = RandomRotation(rng);
  const std::string text = fmt::format(R"(version 4
segment Trunk
  translations xyz
  rotations xyz
  mass 30
  inertia_xxyyzz 1 1.2 0.5
endsegment
segment Neck // mass 0, no degrees of freedom, offset: folded into Trunk
  parent Trunk
  rt 0.1 0.2 0.3 xyz 0 0.01 0.3
  mass 0
endsegment
segment HeadJoint // mass 0 with rotations: merged into Head
  parent Neck
  rt 0 0.2 0 xyz 0 0 0.05
  rotations zy
  mass 0
endsegment
segment Head
  parent HeadJoint
  rtinmatrix 1
  rt {}
  rotations x
  mass 5
  com 0 0.01 0.1
  inertia 0.03 0 0.001 0 0.03 0 0.001 0 0.02
endsegment
segment ShoulderJoint1 // two massless segments in a row, each with one rotation
  parent Trunk
  rt 0 0 0 xyz 0.2 0 0.4
  rotations z
  mass 0
endsegment
segment ShoulderJoint2
  parent ShoulderJoint1
  rt 0.4 0 0 xyz 0 0 0
  rotations x
  mass 0
endsegment
segment Arm
  parent ShoulderJoint2
  rt 0 0 0.3 xyz 0 0 0
  rotations y
  mass 3
  com 0 0 -0.3
  inertia_xxyyzz 0.03 0.03 0.005
endsegment
)",
                                       Matrix4Text(C, Eigen::Vector3d::Zero()));
  const BiomodBody b = ParseBiomod(text, "m.bioMod");
  const BodyModel model = BodyModel::Build(b.segments);
  ASSERT_EQ(model.num_segments(), 3);
  const Segment& head = model.segment(model.FindSegment("Head"));
  ASSERT_EQ(head.axes.size(), 3u);
  EXPECT_EQ(model.coordinate(head.first_coordinate).name, "HeadJoint_RotZ");
  EXPECT_EQ(model.coordinate(head.first_coordinate + 1).name, "HeadJoint_RotY");
  EXPECT_EQ(model.coordinate(head.first_coordinate + 2).name, "Head_RotX");
  const Segment& arm = model.segment(model.FindSegment("Arm"));
  EXPECT_EQ(model.coordinate(arm.first_coordinate).name, "ShoulderJoint1_RotZ");
  EXPECT_EQ(model.coordinate(arm.first_coordinate + 1).name, "ShoulderJoint2_RotX");
  EXPECT_EQ(model.coordinate(arm.first_coordinate + 2).name, "Arm_RotY");
  EXPECT_TRUE(AnyNote(b, "HeadJoint into Head"));
  EXPECT_TRUE(AnyNote(b, "Neck"));
  ExpectBruteForce(b, text, "Trunk", {}, rng, 12);
}

// ---------------------------------------------------------------------------------------------
// Bad models: one DiveFileError each, with the line, the key and a phrase of the problem.

struct Bad {
  std::string what, text;
  int line;
  std::string key, phrase;
};

const std::string kRoot =
    "segment R\ntranslations xyz\nrotations xyz\nmass 10\ninertia_xxyyzz 1 1 1\nendsegment\n";

std::vector<Bad> BadModels() {
  const std::string v = "version 4\n";  // line 1; kRoot is lines 2-7
  return {
      {"empty", "", 1, "version", "empty"},
      {"no version", "segment R\nendsegment\n", 1, "version", "starts with 'version N'"},
      {"version 5", "version 5\n", 1, "version", "1 to 4"},
      {"version twice", v + "version 4\n", 2, "version", "twice"},
      {"unknown top keyword", v + "segmnet R\n", 2, "(file)", "did you mean 'segment'?"},
      {"unknown segment keyword", v + "segment R\ninertie 1 2 3\nendsegment\n", 3, "segment R",
       "did you mean 'inertia'?"},
      {"segment never closed", v + "segment R\nmass 3\n", 2, "segment R", "never closed"},
      {"segment inside a segment", v + "segment R\nmass 3\nsegment S\n", 4, "segment R",
       "before endsegment"},
      {"parent not defined", v + "segment A\nparent B\nendsegment\nsegment B\nendsegment\n", 3,
       "segment A: parent", "not a segment defined above"},
      {"bad expression", v + "segment R\nmass 3**2\nendsegment\n", 3, "segment R: mass",
       "expected a number"},
      {"unknown variable", v + "segment R\nmass $m\nendsegment\n", 3, "segment R: mass",
       "unknown variable '$m'"},
      {"variable twice", v + "variables\n$a 1\n$a 2\nendvariables\n", 4, "variables: $a",
       "defined twice"},
      {"variable in ranges",
       v + "variables\n$a 1\nendvariables\nsegment R\nrotations x\n"
           "rangesQ -$a $a\nendsegment\n",
       7, "segment R: rangesq", "without them"},
      {"a-b+c", v + "segment R\nmass 3-1+1\nendsegment\n", 3, "segment R: mass", "a-(b+c)"},
      {"unclosed parenthesis", v + "segment R\nmass (3\nendsegment\n", 3, "segment R: mass",
       "not closed"},
      {"deep nesting",
       v + "segment R\nmass " + std::string(200, '(') + "1" + std::string(200, ')') +
           "\nendsegment\n",
       3, "segment R: mass", "nested"},
      {"not finite", v + "segment R\nmass 1/0\nendsegment\n", 3, "segment R: mass",
       "not a finite number"},
      {"overflow", v + "segment R\nmass 1e999\nendsegment\n", 3, "segment R: mass", "out of range"},
      {"negative mass", v + "segment R\nmass -2\nendsegment\n", 3, "segment R: mass", "negative"},
      {"inertia too short", v + "segment R\ninertia 1 0 0 0 1 0\nmass 3\nendsegment\n", 4,
       "segment R: inertia", "needs 9 numbers; found 6"},
      {"inertia at the end", v + "segment R\ninertia 1 0 0", 3, "segment R: inertia",
       "end of the file"},
      {"rt not a rotation",
       v + "segment R\nrtinmatrix 1\nrt 1 0 0 0 0 2 0 0 0 0 1 0 0 0 0 1\n"
           "endsegment\n",
       4, "segment R: rt", "not a rotation"},
      {"rt transposed",
       v + "segment R\nrtinmatrix 1\nrt 1 0 0 0 0 1 0 0 0 0 1 0 1 2 3 1\n"
           "endsegment\n",
       4, "segment R: rt", "transposed"},
      {"bad rt sequence", v + "segment R\nrt 0 0 0 xy 0 0 0\nendsegment\n", 3, "segment R: rt",
       "bad RT sequence 'xy'"},
      {"rtinmatrix after rt", v + "segment R\nrt 0 0 0 xyz 0 0 0\nrtinmatrix 1\nendsegment\n", 4,
       "segment R: rtinmatrix", "before RT"},
      {"dof list", v + "segment R\nrotations xw\nendsegment\n", 3, "segment R: rotations",
       "distinct axes of x, y, z"},
      {"dof repeated", v + "segment R\ntranslations xx\nendsegment\n", 3, "segment R: translations",
       "distinct axes"},
      {"translations after ranges",
       v + "segment R\nrotations x\nrangesQ 0 1\ntranslations x\n"
           "endsegment\n",
       5, "segment R: translations", "before the ranges"},
      {"translations below the root",
       v + kRoot +
           "segment A\nparent R\ntranslations z\n"
           "mass 1\nendsegment\n",
       10, "segment A: translations", "below the root R"},
      {"quaternion below the root",
       v + kRoot +
           "segment A\nparent R\nrotations q\nmass 1\n"
           "endsegment\n",
       10, "segment A: rotations", "quaternion"},
      {"two free bodies", v + kRoot + "segment S\ntranslations x\nmass 1\nendsegment\n", 8,
       "segment S", "both hang on the world"},
      {"no free body", v + "segment R\nmass 3\nendsegment\n", 2, "(file)", "moves freely"},
      {"free flight rotating twice",
       v + "segment T\ntranslations xyz\nrotations xz\nmass 0\n"
           "endsegment\nsegment R\nparent T\nrotations yx\n"
           "mass 3\nendsegment\n",
       9, "segment R: rotations", "rotates about an axis twice"},
      {"free flight quaternion and axes",
       v + "segment T\ntranslations xyz\nrotations z\n"
           "mass 0\nendsegment\nsegment R\nparent T\n"
           "rotations q\nmass 3\nendsegment\n",
       9, "segment R: rotations", "quaternion q alone"},
      {"massless free frame with two children",
       v + "segment T\ntranslations xyz\nmass 0\nendsegment\nsegment R\nparent T\nrotations "
           "xyz\nmass 3\nendsegment\nsegment S\nparent T\nmass 1\nendsegment\n",
       2, "segment T", "exactly one segment"},
      {"massless joint with two children",
       v + kRoot +
           "segment J\nparent R\nrotations x\nmass 0\nendsegment\nsegment A\nparent J\n"
           "mass 1\nendsegment\nsegment B\nparent J\nmass 1\nendsegment\n",
       10, "segment J: rotations", "2 child segments"},
      {"massless joint with an offset child",
       v + kRoot +
           "segment J\nparent R\nrotations x\nmass 0\nendsegment\nsegment A\nparent J\n"
           "rt 0 0 0 xyz 0 0 0.1\nmass 1\nendsegment\n",
       10, "segment J: rotations", "offset"},
      {"massless joint over 3 coordinates",
       v + kRoot +
           "segment J\nparent R\nrotations xy\nmass 0\nendsegment\nsegment A\nparent J\n"
           "rotations zx\nmass 1\nendsegment\n",
       10, "segment J: rotations", "more than 3"},
      {"massless with inertia",
       v + kRoot +
           "segment J\nparent R\nmass 0\ninertia_xxyyzz 1 1 1\n"
           "endsegment\n",
       11, "segment J: inertia", "mass 0 with a non-zero inertia"},
      {"triangle inequality",
       v + kRoot +
           "segment A\nparent R\nmass 1\ninertia_xxyyzz 1 1 3\n"
           "endsegment\n",
       11, "segment A: inertia", "triangle inequality"},
      {"marker never closed", v + kRoot + "marker M\nparent R\n", 8, "marker M", "never closed"},
      {"marker parent", v + kRoot + "marker M\nparent Q\nendmarker\n", 9, "marker M: parent",
       "not a segment"},
      {"comment never closed", v + "/* a comment\n\n", 2, "comment", "never closed"},
      {"meshrt before mesh", v + "segment R\nmeshrt 0 0 0 xyz 0 0 0\nendsegment\n", 3,
       "segment R: meshrt", "must follow a mesh"},
      {"mesh file type", v + "segment R\nmeshfile bone.png\nendsegment\n", 3, "segment R: meshfile",
       "not a mesh file"},
      {"variables never closed", v + "variables\n$a 1\n", 2, "variables", "never closed"},
      {"segment twice", v + kRoot + "segment R\nendsegment\n", 8, "segment R", "defined above"},
      {"mass given twice", v + "segment R\nmass 1\nmass 2\nendsegment\n", 4, "segment R: mass",
       "twice"},
  };
}

TEST(Biomod, BadModelsAreRefusedWithLineAndKey) {
  for (const Bad& bad : BadModels()) {
    SCOPED_TRACE(bad.what);
    try {
      const BiomodBody b = ParseBiomod(bad.text, "bad.bioMod");
      ADD_FAILURE() << "accepted:\n" << bad.text;
    } catch (const DiveFileError& e) {
      EXPECT_EQ(e.file(), "bad.bioMod");
      EXPECT_EQ(e.line(), bad.line) << e.what();
      EXPECT_EQ(e.key(), bad.key) << e.what();
      EXPECT_NE(e.problem().find(bad.phrase), std::string::npos) << e.what();
      const std::string message = e.what();
      EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
  }
}

TEST(Biomod, BadModelFilesAreRefusedNamingTheFile) {
  struct File {
    std::string name;
    int line;
    std::string key, phrase;
  };
  for (const File& f : std::vector<File>{
           {"negative_mass.bioMod", 13, "segment Thorax: mass", "negative"},
           {"translations_below_root.bioMod", 13, "segment Arm: translations",
            "below the root Pelvis"},
           {"unknown_keyword.bioMod", 7, "segment Pelvis", "did you mean 'inertiamatrix'?"},
           {"rt_not_a_rotation.bioMod", 15, "segment Leg: rt", "not a rotation"},
           {"two_free_bodies.bioMod", 10, "segment Ball", "both hang on the world"}}) {
    const std::string path = SALTO_SOURCE_DIR "/tests/bad/biomod/" + f.name;
    try {
      LoadBiomod(path);
      ADD_FAILURE() << f.name << " accepted";
    } catch (const DiveFileError& e) {
      EXPECT_EQ(e.file(), path);
      EXPECT_EQ(e.line(), f.line) << e.what();
      EXPECT_EQ(e.key(), f.key) << e.what();
      EXPECT_NE(e.problem().find(f.phrase), std::string::npos) << e.what();
    }
  }
}

TEST(Biomod, UnreadableFilesAreRefused) {
  for (const std::string& path : {std::string(SALTO_SOURCE_DIR "/tests/no_such.bioMod"),
                                  std::string(SALTO_SOURCE_DIR "/tests")}) {
    try {
      LoadBiomod(path);
      ADD_FAILURE() << path;
    } catch (const DiveFileError& e) {
      EXPECT_EQ(e.line(), 0);
      EXPECT_EQ(e.key(), "(file)");
    }
  }
}

// ---------------------------------------------------------------------------------------------
// The writer.

// The round trip keeps the number and order of coordinates and the mass properties, including
// the momentum shift A at a random shape velocity.
void ExpectRoundTrip(const BodyModel& body, const BiomodOptions& options, std::mt19937_64& rng,
                     std::string* text_out = nullptr) {
  const std::string text = BiomodText(body, "round trip", options);
  if (text_out) *text_out = text;
  BodyModel again = body;
  try {
    again = BodyModel::Build(ParseBiomod(text, "written.bioMod", options).segments);
  } catch (const DiveFileError& e) {
    FAIL() << e.what() << "\n" << text;
  }
  ASSERT_EQ(again.num_coordinates(), body.num_coordinates()) << text;
  std::uniform_real_distribution<double> angle(-kAngleRange, kAngleRange);
  for (int trial = 0; trial < 8; ++trial) {
    Eigen::VectorXd q(body.num_coordinates()), qdot(body.num_coordinates());
    double rate = 0;  // |qdot|, summed here: GCC 12 misreads Eigen's AVX-512 reduction
    for (int c = 0; c < body.num_coordinates(); ++c) {
      q(c) = angle(rng), qdot(c) = angle(rng);
      rate += qdot(c) * qdot(c);
    }
    rate = std::sqrt(rate);
    if (trial == 0) q.setZero();
    const MassProperties a = At(body, q, qdot), b = At(again, q, qdot);
    const double scale = a.I_Cm_B.norm();
    EXPECT_NEAR(a.mass, b.mass, kMassTolerance * a.mass);
    EXPECT_LT((a.p_BoCm_B - b.p_BoCm_B).norm(), kExact);
    EXPECT_LT((a.I_Cm_B - b.I_Cm_B).norm(), kExact * scale) << a.I_Cm_B << "\n" << b.I_Cm_B;
    const Eigen::Vector3d dA = a.A_B - b.A_B;
    EXPECT_LT(dA.norm(), kExact * scale * (1 + rate)) << trial;
  }
}

TEST(Biomod, PresetsRoundTrip) {
  std::mt19937_64 rng(11);
  for (const BiomodOptions& o : {BiomodOptions{}, kJeCh, BiomodOptions{"z", "x"}}) {
    std::string text;
    ExpectRoundTrip(BodyModel::Build(Human()), o, rng, &text);
    // the presets' axes are signed frame axes: no massless intermediate segment is needed
    EXPECT_EQ(text.find("mass 0\n"), std::string::npos) << text;
    EXPECT_NE(text.find("translations xyz\n\trotations xyz"), std::string::npos);
    EXPECT_NE(text.find("// left_shoulder_abduction, left_shoulder_flexion"), std::string::npos);
    ExpectRoundTrip(BodyModel::Build(OneArmDiver()), o, rng);
  }
}

// A random tree whose joints have 0 to 3 coordinates about arbitrary axes: random, signed
// frame axes, perpendicular pairs and triples of a random frame, and repeated axes.
BodyModel RandomBody(std::mt19937_64& rng, int segments) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.1, 1.0);
  std::vector<SegmentSpec> specs;
  for (int i = 0; i < segments; ++i) {
    SegmentSpec s;
    s.name = i == 0 ? "trunk" : fmt::format("part {}", i);  // a space: the writer renames it
    if (i > 0) s.parent = specs[std::uniform_int_distribution<int>(0, i - 1)(rng)].name;
    s.mass = 10 * u(rng);
    s.p_SoScm_S = 0.2 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    // principal moments a + b, b + c, c + a always satisfy the triangle inequality
    const double a = u(rng), b = u(rng), c = u(rng);
    const Eigen::Matrix3d R = RandomRotation(rng);
    s.I_Scm_S = R * Eigen::Vector3d(a + b, b + c, c + a).asDiagonal() * R.transpose();
    s.p_PoSo_P = 0.3 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    s.R_PJ0 = RandomRotation(rng);
    const int n = i == 0 ? 0 : std::uniform_int_distribution<int>(0, 3)(rng);
    const Eigen::Matrix3d F = RandomRotation(rng);
    const int kind = std::uniform_int_distribution<int>(0, 3)(rng);
    for (int j = 0; j < n; ++j) {
      Eigen::Vector3d axis;
      if (kind == 0) axis = Eigen::Vector3d(g(rng), g(rng), g(rng));                    // arbitrary
      if (kind == 1) axis = (j % 2 ? -1.0 : 1.0) * Eigen::Vector3d::Unit((j + i) % 3);  // signed
      if (kind == 2) axis = F.col(j);  // perpendicular
      if (kind == 3) axis = j == 1 ? Eigen::Vector3d(-F.col(0)) : Eigen::Vector3d(F.col(0));
      s.coordinates.push_back({fmt::format("q{}_{}", i, j), axis});
    }
    specs.push_back(s);
  }
  return BodyModel::Build(specs);
}

TEST(Biomod, RandomTreesRoundTrip) {
  std::mt19937_64 rng(2024);
  for (int trial = 0; trial < 40; ++trial) {
    SCOPED_TRACE(trial);
    const BiomodOptions o = trial % 2 ? BiomodOptions{} : kJeCh;
    ExpectRoundTrip(RandomBody(rng, 2 + trial % 9), o, rng);
  }
}

TEST(Biomod, WrittenSharedModelsReadBack) {
  std::mt19937_64 rng(5);
  for (const auto& m : SharedModels()) {
    SCOPED_TRACE(m.file);
    ExpectRoundTrip(BodyModel::Build(LoadBiomod(ModelPath(m.file), m.options).segments), m.options,
                    rng);
  }
}

TEST(Biomod, WriterNumbersArePlainDecimals) {
  // biorbd reads an e exponent as an operator and rounds its result to 6 decimals: the writer
  // spells every number out, with the shortest round-trip digits
  std::vector<SegmentSpec> specs = OneArmDiver();
  specs[0].p_SoScm_S = Eigen::Vector3d(1.25e-17, -3e-9, 0.1);
  const BodyModel body = BodyModel::Build(specs);
  const BiomodOptions same{"x", "y"};  // model axes = salto's: the numbers as given
  const std::string text = BiomodText(body, "small\nnumbers", same);
  EXPECT_EQ(text.find("e-"), std::string::npos) << text;
  EXPECT_NE(text.find("0.0000000000000000125 -0.000000003 0.1"), std::string::npos) << text;
  EXPECT_EQ(text.rfind("// small\n// numbers\n", 0), 0u) << text;
  const BiomodBody again = ParseBiomod(text, "w.bioMod", same);
  EXPECT_EQ(again.segments[0].p_SoScm_S, specs[0].p_SoScm_S);
}

}  // namespace
}  // namespace salto::io
