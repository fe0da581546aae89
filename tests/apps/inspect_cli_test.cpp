// `impnav inspect` (apps/impnav/inspect.cpp) run as a program: the JSON it prints equals the
// library's values and the spec's reference values, --batch, and bad input of every kind giving
// exit status 2 with exactly one line on stderr, never a crash.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "impnav/model/chain_forward_dynamics.hpp"
#include "impnav/model/chain_kinematics.hpp"
#include "impnav/model/chain_loader.hpp"
#include "impnav/model/dynamics.hpp"
#include "impnav/model/kinematics.hpp"

namespace impnav {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

struct CliResult {
  int status = -1;  // exit status; -1 if the program did not exit normally
  int signal = 0;   // the signal that killed it, if one did
  std::string out, err;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

std::string quoted(const std::string& arg) {
  std::string q = "'";
  for (char c : arg) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs `impnav <args>` with `input` on stdin. `exec` makes the shell become the CLI, so the wait
// status std::system returns is the CLI's own (a signal is seen as a signal, not as 128 + n).
CliResult runCli(const std::vector<std::string>& args, const std::string& input = "") {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) /
                       std::string("inspect_cli_")
                           .append(std::to_string(::getpid()))
                           .append("_")
                           .append(::testing::UnitTest::GetInstance()->current_test_info()->name());
  fs::create_directories(dir);
  std::ofstream(dir / "in", std::ios::binary) << input;
  // (built with append: GCC 12's -Wrestrict misfires on "literal" + std::string at -O3)
  std::string cmd = "exec ";
  cmd.append(quoted(IMPNAV_CLI_PATH));
  for (const auto& a : args) cmd.append(" ").append(quoted(a));
  cmd.append(" <").append(quoted((dir / "in").string()));
  cmd.append(" >").append(quoted((dir / "out").string()));
  cmd.append(" 2>").append(quoted((dir / "err").string()));
  const int w = std::system(cmd.c_str());
  CliResult r;
  if (WIFEXITED(w)) r.status = WEXITSTATUS(w);
  if (WIFSIGNALED(w)) r.signal = WTERMSIG(w);
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  fs::remove_all(dir);
  return r;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream s(text);
  for (std::string l; std::getline(s, l);) v.push_back(l);
  return v;
}

template <int N>
Vec<N> vec(const Json& j) {
  EXPECT_TRUE(j.is_array() && j.size() == static_cast<std::size_t>(N)) << j.dump();
  Vec<N> v = Vec<N>::Zero();
  for (int i = 0; i < N && i < static_cast<int>(j.size()); ++i) v[i] = j[i].get<double>();
  return v;
}

template <int N>
Mat<N> mat(const Json& j) {
  EXPECT_TRUE(j.is_array() && j.size() == static_cast<std::size_t>(N)) << j.dump();
  Mat<N> m = Mat<N>::Zero();
  for (int i = 0; i < N && i < static_cast<int>(j.size()); ++i) m.row(i) = vec<N>(j[i]).transpose();
  return m;
}

// The JSON of one state is exactly the library's values (nlohmann writes the shortest text that
// reads back to the same double, so equality is exact), keys in the documented order.
template <int N>
void expectLibraryValues(const Json& j, const Model<N>& model, const Vec<N>& q, const Vec<N>& qd,
                         const Vec<N>& tau) {
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"x", "J", "Jdot_qd", "M", "bias", "qdd"}));
  EXPECT_EQ(vec<N>(j["x"]), toolPosition(model, q));
  EXPECT_EQ(mat<N>(j["J"]), toolJacobian(model, q));
  EXPECT_EQ(vec<N>(j["Jdot_qd"]), toolJdotQd(model, q, qd));
  EXPECT_EQ(mat<N>(j["M"]), massMatrix(model, q));
  EXPECT_EQ(vec<N>(j["bias"]), bias(model, q, qd));
  EXPECT_EQ(vec<N>(j["qdd"]), forwardDynamics(model, q, qd, tau));
}

void expectSuccess(const CliResult& r, std::size_t out_lines = 1) {
  EXPECT_EQ(r.signal, 0);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(lines(r.out).size(), out_lines) << r.out;
}

TEST(InspectCli, Elbow3SpecStateMatchesLibraryAndSpec) {
  const CliResult r = runCli({"inspect", "--robot", "elbow3", "--q", "0.3,-0.7,1.1", "--qd",
                              "0.5,-1.2,2.0", "--tau", "1,-2,0.5"});
  expectSuccess(r);
  const Json j = Json::parse(r.out);
  const Vec<3> q(0.3, -0.7, 1.1), qd(0.5, -1.2, 2.0), tau(1, -2, 0.5);
  expectLibraryValues<3>(j, elbow3Model(), q, qd, tau);
  // robots.md, 9 significant digits
  EXPECT_NEAR(j["x"][0].get<double>(), 0.483181448, 5e-10);
  EXPECT_NEAR(j["x"][1].get<double>(), 0.149465537, 5e-10);
  EXPECT_NEAR(j["x"][2].get<double>(), 0.113560197, 5e-10);
  EXPECT_NEAR(j["M"][0][0].get<double>(), 0.540501495, 5e-10);
  EXPECT_NEAR(j["M"][1][1].get<double>(), 0.551647302, 5e-10);
  EXPECT_NEAR(j["M"][1][2].get<double>(), 0.185823651, 5e-10);
  EXPECT_NEAR(j["M"][2][2].get<double>(), 0.145, 5e-10);
  EXPECT_NEAR(j["bias"][0].get<double>(), -0.318419164, 5e-10);
  EXPECT_NEAR(j["bias"][1].get<double>(), 9.49399360, 5e-9);
  EXPECT_NEAR(j["bias"][2].get<double>(), 2.84579687, 5e-9);
  EXPECT_NEAR(j["qdd"][0].get<double>(), 2.43925165, 5e-9);
  EXPECT_NEAR(j["qdd"][1].get<double>(), -27.0736263, 5e-8);
  EXPECT_NEAR(j["qdd"][2].get<double>(), 18.5180911, 5e-8);
}

TEST(InspectCli, Elbow3AtZeroDefaultsToRest) {
  // --qd and --tau default to 0; the spec's first reference row.
  const CliResult r = runCli({"inspect", "--robot", "elbow3", "--q", "0,0,0"});
  expectSuccess(r);
  const Json j = Json::parse(r.out);
  expectLibraryValues<3>(j, elbow3Model(), Vec<3>::Zero(), Vec<3>::Zero(), Vec<3>::Zero());
  EXPECT_NEAR(j["bias"][1].get<double>(), 11.772, 1e-12);
  EXPECT_NEAR(j["bias"][2].get<double>(), 2.943, 1e-12);
  EXPECT_NEAR(j["M"][1][2].get<double>(), 0.235, 1e-12);
}

TEST(InspectCli, Planar2WithAndWithoutGravity) {
  const Vec<2> q(0.3, 1.0), qd(0.5, -0.7), tau = Vec<2>::Zero();
  {
    const CliResult r =
        runCli({"inspect", "--robot", "planar2", "--q", "0.3,1.0", "--qd", "0.5,-0.7"});
    expectSuccess(r);
    const Json j = Json::parse(r.out);
    expectLibraryValues<2>(j, planar2Model(), q, qd, tau);
    EXPECT_NEAR(j["bias"][0].get<double>(), 0.0318076032, 5e-11);
    EXPECT_NEAR(j["bias"][1].get<double>(), 0.0378661943, 5e-11);
    EXPECT_NEAR(j["qdd"][0].get<double>(), 0.0862498158, 5e-11);
    EXPECT_NEAR(j["qdd"][1].get<double>(), -0.343218536, 5e-10);
  }
  {
    // --gravity is the 2-vector in the arm's plane
    const CliResult r = runCli({"inspect", "--robot", "planar2", "--q", "0.3,1.0", "--qd",
                                "0.5,-0.7", "--gravity", "0,-9.81"});
    expectSuccess(r);
    const Json j = Json::parse(r.out);
    auto p = planar2Parameters();
    p.gravity = Vec3(0.0, -9.81, 0.0);
    expectLibraryValues<2>(j, buildModel(p), q, qd, tau);
    EXPECT_NEAR(j["bias"][0].get<double>(), 12.8525269, 5e-8);
    EXPECT_NEAR(j["bias"][1].get<double>(), 1.61236430, 5e-9);
    EXPECT_NEAR(j["qdd"][0].get<double>(), -33.7254512, 5e-8);
    EXPECT_NEAR(j["qdd"][1].get<double>(), 42.9898108, 5e-8);
  }
}

TEST(InspectCli, PayloadFrictionAndGravityOptions) {
  const CliResult r = runCli({"inspect", "--robot", "elbow3", "--q=-0.3,0.5,-1", "--qd",
                              "0.1,-0.2,0.3", "--tau", "1,2,3", "--gravity", "1,2,-9", "--payload",
                              "0.5", "--viscous", "0.2", "--coulomb", "0.1"});
  expectSuccess(r);
  auto p = elbow3Parameters();
  p.gravity = Vec3(1, 2, -9);
  p.payload = 0.5;
  p.viscous.setConstant(0.2);
  p.coulomb.setConstant(0.1);
  expectLibraryValues<3>(Json::parse(r.out), buildModel(p), Vec<3>(-0.3, 0.5, -1),
                         Vec<3>(0.1, -0.2, 0.3), Vec<3>(1, 2, 3));
  // a negative first value after a space is a value, not an option
  const CliResult neg = runCli({"inspect", "--robot", "elbow3", "--q", "-0.3,0.5,-1"});
  expectSuccess(neg);
}

TEST(InspectCli, BatchPrintsOneObjectPerLine) {
  // Whitespace of any kind between numbers, a blank line skipped, CRLF tolerated.
  const std::string input =
      "0.3 -0.7 1.1 0.5 -1.2 2.0 1 -2 0.5\n"
      "\n"
      "0 0 0  0 0 0\t0 0 0\r\n"
      "1e-3 -2.5 0.25 3 2 1 -1 -2 -3\n";
  const CliResult r = runCli({"inspect", "--robot", "elbow3", "--batch"}, input);
  expectSuccess(r, 3);
  const auto out = lines(r.out);
  const Model<3> arm = elbow3Model();
  ASSERT_EQ(out.size(), 3u);
  expectLibraryValues<3>(Json::parse(out[0]), arm, Vec<3>(0.3, -0.7, 1.1), Vec<3>(0.5, -1.2, 2.0),
                         Vec<3>(1, -2, 0.5));
  expectLibraryValues<3>(Json::parse(out[1]), arm, Vec<3>::Zero(), Vec<3>::Zero(), Vec<3>::Zero());
  expectLibraryValues<3>(Json::parse(out[2]), arm, Vec<3>(1e-3, -2.5, 0.25), Vec<3>(3, 2, 1),
                         Vec<3>(-1, -2, -3));
  // planar2 batch with gravity; empty stdin prints nothing and succeeds
  const CliResult r2 = runCli({"inspect", "--robot", "planar2", "--batch", "--gravity", "0,-9.81"},
                              "0.3 1.0 0.5 -0.7 0 0\n0.1 0.2 0 0 1 1\n");
  expectSuccess(r2, 2);
  const CliResult empty = runCli({"inspect", "--robot", "planar2", "--batch"}, "");
  expectSuccess(empty, 0);
}

// ------------------------------------------------------------------------------------------
// Bad input: status 2, exactly one non-empty line on stderr that says what was wrong, nothing
// on stdout (for --batch: nothing after the lines before the bad one), and never a signal.

struct BadCase {
  std::string name;
  std::vector<std::string> args;
  std::string input;
  std::string says;  // a piece of the message that shows it names the problem
  std::size_t out_lines = 0;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class InspectBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(InspectBadInput, ExitsWithStatus2AndOneLine) {
  const BadCase& c = GetParam();
  std::vector<std::string> args = c.args;
  const CliResult r = runCli(args, c.input);
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal;
  EXPECT_EQ(r.status, 2) << "stderr: " << r.err;
  const auto err = lines(r.err);
  ASSERT_EQ(err.size(), 1u) << "stderr: '" << r.err << "'";
  EXPECT_FALSE(err[0].empty());
  EXPECT_EQ(r.err.back(), '\n');
  EXPECT_NE(err[0].find(c.says), std::string::npos) << "stderr: " << err[0];
  EXPECT_EQ(lines(r.out).size(), c.out_lines) << "stdout: " << r.out;
}

std::vector<std::string> e3(std::vector<std::string> more) {
  std::vector<std::string> a = {"inspect", "--robot", "elbow3"};
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

const std::string kGood3 = "0.1 0.2 -0.3 0 0 0 0 0 0\n";
const char kGarbage[] = "0 0 0 \x01\xff\x00 0 0 0 0 0\n";  // control bytes and a NUL

std::string badCaseName(const ::testing::TestParamInfo<BadCase>& i) { return i.param.name; }

INSTANTIATE_TEST_SUITE_P(
    Cases, InspectBadInput,
    ::testing::Values(
        BadCase{"too_few_joints", e3({"--q", "0.1,0.2"}), "", "expected 3"},
        BadCase{"too_many_joints", e3({"--q", "0.1,0.2,0.3,0.4"}), "", "expected 3"},
        BadCase{"planar2_three_joints",
                {"inspect", "--robot", "planar2", "--q", "1,2,3"},
                "",
                "expected 2"},
        BadCase{"qd_wrong_count", e3({"--q", "0,0,0", "--qd", "1,2"}), "", "--qd"},
        BadCase{"tau_wrong_count", e3({"--q", "0,0,0", "--tau", "1"}), "", "--tau"},
        BadCase{"not_a_number", e3({"--q", "a,b,c"}), "", "'a'"},
        BadCase{"trailing_garbage", e3({"--q", "0.1,0.2,0.3x"}), "", "0.3x"},
        BadCase{"hex", e3({"--q", "0x10,0,0"}), "", "0x10"},
        BadCase{"nan", e3({"--q", "nan,0,0"}), "", "nan"},
        BadCase{"NaN_in_qd", e3({"--q", "0,0,0", "--qd", "0,NaN,0"}), "", "NaN"},
        BadCase{"inf", e3({"--q", "inf,0,0"}), "", "inf"},
        BadCase{"overflow_to_inf", e3({"--q", "1e999,0,0"}), "", "1e999"},
        BadCase{"empty_q", e3({"--q", ""}), "", "--q"},
        BadCase{"empty_value", e3({"--q", "0.1,,0.3"}), "", "empty"},
        BadCase{"trailing_comma", e3({"--q", "0.1,0.2,0.3,"}), "", "empty"},
        BadCase{"missing_q", e3({}), "", "--q"},
        BadCase{"unknown_robot", {"inspect", "--robot", "puma560", "--q", "0,0,0"}, "", "puma560"},
        BadCase{"missing_robot", {"inspect", "--q", "0,0,0"}, "", "--robot"},
        BadCase{"unknown_option", e3({"--q", "0,0,0", "--frobnicate", "3"}), "", "frobnicate"},
        BadCase{"stray_argument", e3({"--q", "0,0,0", "extra"}), "", "extra"},
        BadCase{"no_subcommand", {}, "", "a command is required"},
        BadCase{"unknown_subcommand", {"frobnicate"}, "", "'frobnicate' is not a command"},
        BadCase{"gravity_wrong_count", e3({"--q", "0,0,0", "--gravity", "0,-9.81"}), "",
                "--gravity"},
        BadCase{"planar2_gravity_3d",
                {"inspect", "--robot", "planar2", "--q", "0,0", "--gravity", "0,0,-9.81"},
                "",
                "--gravity"},
        BadCase{"negative_payload", e3({"--q", "0,0,0", "--payload", "-1"}), "", "payload"},
        BadCase{"nan_payload", e3({"--q", "0,0,0", "--payload", "nan"}), "", "payload"},
        BadCase{"payload_not_a_number", e3({"--q", "0,0,0", "--payload", "heavy"}), "", "payload"},
        BadCase{"negative_friction", e3({"--q", "0,0,0", "--viscous", "-0.1"}), "", "viscous"},
        BadCase{"overflowing_state", e3({"--q", "0,0,0", "--qd", "1e200,1e200,1e200"}), "",
                "not finite"},
        BadCase{"overflowing_torque", e3({"--q", "0,0,0", "--tau", "1e308,1e308,1e308"}), "",
                "not finite"},
        BadCase{"batch_with_q", e3({"--batch", "--q", "0,0,0"}), "", "--batch"},
        BadCase{"batch_short_line", e3({"--batch"}), "0.1 0.2 0.3 0 0\n", "line 1"},
        BadCase{"batch_long_line", e3({"--batch"}), "0 0 0 0 0 0 0 0 0 0\n", "expected 9"},
        BadCase{"batch_non_number", e3({"--batch"}), "0 0 0 0 0 0 0 0 zero\n", "zero"},
        BadCase{"batch_nan", e3({"--batch"}), "0 0 nan 0 0 0 0 0 0\n", "nan"},
        BadCase{"batch_commas", e3({"--batch"}), "0,0,0,0,0,0,0,0,0\n", "line 1"},
        BadCase{"batch_bad_second_line", e3({"--batch"}), kGood3 + "0 0 0 0 0 0 0 0 inf\n",
                "line 2", 1},
        BadCase{"batch_overflow_third_line", e3({"--batch"}),
                kGood3 + kGood3 + "0 0 0 1e200 1e200 1e200 0 0 0\n", "line 3", 2},
        BadCase{"batch_binary_garbage", e3({"--batch"}),
                std::string(kGarbage, sizeof(kGarbage) - 1), "line 1"}),
    badCaseName);

// --- arms from files (bundled panda / ur5e, any URDF or MJCF) -----------------------------------

Eigen::MatrixXd rowsOf(const Json& j) {
  Eigen::MatrixXd m(j.size(), j.empty() ? 0 : j[0].size());
  for (std::size_t r = 0; r < j.size(); ++r)
    for (std::size_t c = 0; c < j[r].size(); ++c) m(r, c) = j[r][c].get<double>();
  return m;
}
Eigen::VectorXd listOf(const Json& j) {
  Eigen::VectorXd v(j.size());
  for (std::size_t i = 0; i < j.size(); ++i) v[i] = j[i].get<double>();
  return v;
}

void expectChainValues(const Json& j, const Chain& c, const ChainVec& q, const ChainVec& qd,
                       const ChainVec& tau) {
  std::vector<std::string> keys;
  for (const auto& item : j.items()) keys.push_back(item.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"x", "J", "Jdot_qd", "M", "bias", "qdd", "R", "Jr"}));
  ChainData d = makeChainData(c);
  chainForwardDynamics(c, d, q, qd, tau);
  chainJacobians(c, d);
  chainJdotQd(c, d, qd);
  EXPECT_EQ(listOf(j["x"]), Eigen::VectorXd(d.tool_p));
  EXPECT_EQ(rowsOf(j["J"]), Eigen::MatrixXd(d.J));  // 3 x n
  EXPECT_EQ(listOf(j["Jdot_qd"]), Eigen::VectorXd(d.Jdot_qd));
  EXPECT_EQ(rowsOf(j["M"]), Eigen::MatrixXd(d.M));
  EXPECT_EQ(listOf(j["bias"]), Eigen::VectorXd(d.bias));
  EXPECT_EQ(listOf(j["qdd"]), Eigen::VectorXd(d.qdd));
  EXPECT_EQ(rowsOf(j["R"]), Eigen::MatrixXd(d.tool_R));
  EXPECT_EQ(rowsOf(j["Jr"]), Eigen::MatrixXd(d.Jr));
}

TEST(InspectCli, PandaStateMatchesLibrary) {
  const CliResult r = runCli({"inspect", "--robot", "panda", "--q", "0,-0.785,0,-2.356,0,1.571,0.785",
                              "--qd", "0.1,0.2,-0.3,0.4,0.5,-0.6,0.7", "--tau", "1,2,3,4,0.5,0.6,0.7"});
  expectSuccess(r);
  const Json j = Json::parse(r.out);
  ASSERT_EQ(j["J"].size(), 3u);
  ASSERT_EQ(j["J"][0].size(), 7u);
  ASSERT_EQ(j["Jr"][0].size(), 7u);
  ChainVec q(7), qd(7), tau(7);
  q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  qd << 0.1, 0.2, -0.3, 0.4, 0.5, -0.6, 0.7;
  tau << 1, 2, 3, 4, 0.5, 0.6, 0.7;
  expectChainValues(j, loadBundledArm("panda"), q, qd, tau);
}

TEST(InspectCli, FileWithToolGravityAndBatch) {
  const std::string file = std::string(IMPNAV_SOURCE_DIR) + "/robots/ur5e.urdf";
  const CliResult r = runCli({"inspect", "--robot", file, "--tool", "wrist_2_link", "--gravity",
                              "0,0,0", "--batch"},
                             "0.1 -1 1 -1 0.5  0 0 0 0 0  0 0 0 0 0\n\n"
                             "0 0 0 0 0  1 1 1 1 1  0 1 0 1 0\n");
  expectSuccess(r, 2);
  const auto out = lines(r.out);
  ChainOptions o{"wrist_2_link", Vec3::Zero()};
  const Chain c = loadChainFile(file, o);
  ASSERT_EQ(c.dof, 5);
  const Json j0 = Json::parse(out[0]);
  EXPECT_EQ(listOf(j0["bias"]), Eigen::VectorXd::Zero(5)) << "no gravity, at rest";
  ChainVec qd = ChainVec::Constant(5, 1.0), tau(5);
  tau << 0, 1, 0, 1, 0;
  const ChainVec q1 = ChainVec::Zero(5);
  EXPECT_EQ(Json::parse(out[1]), Json::parse(runCli({"inspect", "--robot", file, "--tool",
                                                      "wrist_2_link", "--gravity", "0,0,0", "--q",
                                                      "0,0,0,0,0", "--qd", "1,1,1,1,1", "--tau",
                                                      "0,1,0,1,0"}).out));
  const CliResult r1 = runCli({"inspect", "--robot", file, "--tool", "wrist_2_link", "--gravity",
                               "0,0,0", "--q", "0,0,0,0,0", "--qd", "1,1,1,1,1", "--tau", "0,1,0,1,0"});
  expectSuccess(r1);
  expectChainValues(Json::parse(r1.out), c, q1, qd, tau);
}

TEST(InspectCli, BadRobotFilesAreOneLineAndStatus2) {
  const fs::path dir = fs::path(IMPNAV_TEST_TMP) / "inspect_bad_robot";
  fs::create_directories(dir);
  std::ofstream(dir / "zero_axis.urdf")
      << "<robot name=\"r\"><link name=\"a\"/><link name=\"b\"><inertial><mass value=\"1\"/>"
         "<inertia ixx=\"1\" iyy=\"1\" izz=\"1\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/></inertial></link>"
         "<joint name=\"j\" type=\"continuous\"><parent link=\"a\"/><child link=\"b\"/>"
         "<axis xyz=\"0 0 0\"/></joint></robot>";
  std::ofstream(dir / "text.urdf") << "hello";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--robot", (dir / "zero_axis.urdf").string(), "--q", "0"}, "joint 'j': axis is zero"},
      {{"--robot", (dir / "text.urdf").string(), "--q", "0"}, "not a robot file"},
      {{"--robot", (dir / "missing.urdf").string(), "--q", "0"}, "unknown robot"},
      {{"--robot", "panda", "--tool", "nope", "--q", "0"}, "no link 'nope' for the tool"},
      {{"--robot", "panda", "--q", "0,0"}, "--q: expected 7 comma-separated numbers, got 2"},
      {{"--robot", "ur5e", "--gravity", "0,-9.81", "--q", "0,0,0,0,0,0"}, "--gravity: expected 3"},
      {{"--robot", "elbow3", "--tool", "x", "--q", "0,0,0"}, "--tool"},
  };
  for (const auto& [args, expected] : cases) {
    std::vector<std::string> a{"inspect"};
    a.insert(a.end(), args.begin(), args.end());
    const CliResult r = runCli(a);
    EXPECT_EQ(r.signal, 0);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace impnav
