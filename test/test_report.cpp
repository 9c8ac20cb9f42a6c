// gtest (no master): scripts/report on the committed test data (test/fixtures/report) writes the
// three tables, every figure, each row's checkpoint and command, the paper's values beside ours;
// a malformed spec exits 2 and names the key to fix. Also the scripts' helpers: curve_table.py,
// plot_training.py, and hs_free_port (scripts/free_port.sh), the master port of a script.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {
const std::string kRoot = HS_PACKAGE_ROOT;

std::string run(const std::string& cmd, int& rc) {
  std::string out;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) {
    rc = -1;
    return out;
  }
  std::array<char, 4096> buf;
  for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), p)) > 0;) out.append(buf.data(), n);
  const int st = pclose(p);
  rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

bool isPng(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  char magic[8] = {};
  f.read(magic, 8);
  return f && std::string(magic + 1, 3) == "PNG" && fs::file_size(p) > 1000;
}

/// The line of `md` that starts with "| <label> |".
std::string row(const std::string& md, const std::string& label) {
  const auto at = md.find("\n| " + label + " |");
  if (at == std::string::npos) return "";
  return md.substr(at + 1, md.find('\n', at + 1) - at - 1);
}

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hs_report_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}
}  // namespace

TEST(Report, FillsEveryTableAndFigureFromTestData) {
  const fs::path out = freshDir("ok");
  int rc = 0;
  const std::string log = run(kRoot + "/scripts/report " + kRoot + "/test/fixtures/report/report.yaml --out " + out.string(), rc);
  ASSERT_EQ(rc, 0) << log;
  const std::string md = slurp(out / "report.md");
  for (const char* h : {"## 1. Grasp success and learning speed per ablation", "## 2. Zero-shot grasp success per unseen object",
                        "## 3. Composition success per stand-up variant"}) {
    EXPECT_NE(md.find(h), std::string::npos) << h;
  }
  // Ablation rows: our pass rates from evaluation.yaml, the run's length from progress.csv, the
  // paper's row it is compared with.
  const std::string chwsc = row(md, "grasp_hand_quick CHWSC(6)");
  ASSERT_FALSE(chwsc.empty()) << md;
  EXPECT_NE(chwsc.find("| chwsc(6) |"), std::string::npos) << chwsc;
  EXPECT_NE(chwsc.find("| 44 % | 0 % | 3 % | **0 %** | 456 |"), std::string::npos) << chwsc;
  EXPECT_NE(chwsc.find("| 662 |"), std::string::npos) << chwsc;  // iterations of the run
  EXPECT_NE(chwsc.find("| 93 % | 414376 | 23907 |"), std::string::npos) << chwsc;  // paper: CHWSC(6), D(1)
  const std::string none = row(md, "grasp_hand_quick none");
  EXPECT_NE(none.find("| none |"), std::string::npos) << none;
  EXPECT_NE(none.find("| 11 % |"), std::string::npos) << none;
  EXPECT_NE(none.find("| 0 % | 240376 | 37782 |"), std::string::npos) << none;  // paper: No CHWSC, D(1)
  const std::string missing = row(md, "CHWSC(0), D(1)");
  EXPECT_NE(missing.find("not run"), std::string::npos) << missing;
  EXPECT_NE(md.find("not run: no `"), std::string::npos);
  EXPECT_NE(md.find("scenario:=grasp_chwsc0_d1"), std::string::npos);  // the command of the row not run
  // Zero-shot and composition rows with the paper's values.
  const std::string sphere = row(md, "sphere");
  EXPECT_NE(sphere.find("| 98 % |"), std::string::npos) << sphere;
  const std::string comp = row(md, "standup_quick alone (not composed)");
  EXPECT_NE(comp.find("| 100 % |"), std::string::npos) << comp;
  // Provenance: each evaluated row names its checkpoint and command.
  EXPECT_NE(md.find("models/grasp_hand_quick.pt"), std::string::npos);
  EXPECT_NE(md.find("evaluate.launch"), std::string::npos);
  // Every figure exists and is a PNG, and report.md links it.
  for (const char* png : {"score_passing_grasp_hand_quick_chwsc_6.png", "score_passing_grasp_hand_quick_none.png",
                          "learning_curves_ablation.png", "zero_shot.png", "composition.png"}) {
    EXPECT_TRUE(isPng(out / "images" / png)) << png;
    EXPECT_NE(md.find(std::string("images/") + png), std::string::npos) << png;
  }
  // Nothing half-written is left behind.
  for (const auto& e : fs::recursive_directory_iterator(out)) EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  fs::remove_all(out);
}

TEST(Report, MalformedSpecNamesTheKey) {
  const fs::path out = freshDir("bad");
  fs::create_directories(out);
  {
    std::ofstream(out / "bad.yaml") << "ablation: {id: x}\n";
  }
  int rc = 0;
  std::string log = run(kRoot + "/scripts/report " + (out / "bad.yaml").string() + " --out " + (out / "r").string(), rc);
  EXPECT_EQ(rc, 2) << log;
  EXPECT_NE(log.find("REPORT.ablation"), std::string::npos) << log;
  {
    std::ofstream(out / "typo.yaml") << "ablations: []\n";
  }
  log = run(kRoot + "/scripts/report " + (out / "typo.yaml").string() + " --out " + (out / "r").string(), rc);
  EXPECT_EQ(rc, 2) << log;
  EXPECT_NE(log.find("unknown keys ['ablations']"), std::string::npos) << log;
  // An evaluation directory whose evaluation.yaml is not trainer_node's.
  fs::create_directories(out / "ev");
  {
    std::ofstream(out / "ev" / "evaluation.yaml") << "episodes: 3\n";
    std::ofstream(out / "wrong.yaml") << "zero_shot: [{object: sphere, evaluation: ev}]\n";
  }
  log = run(kRoot + "/scripts/report " + (out / "wrong.yaml").string() + " --out " + (out / "r").string(), rc);
  EXPECT_EQ(rc, 2) << log;
  EXPECT_NE(log.find("no success_rate"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "r" / "report.md"));
  fs::remove_all(out);
}

TEST(CurveTable, WeighsSuccessByEpisodesPerInterval) {
  // Four iterations: 32 episodes at 0.5 (10 s), none (50 s), 32 at 0.25 (70 s), 16 at 1.0 (130 s).
  const fs::path out = freshDir("curve");
  fs::create_directories(out);
  {
    std::ofstream f(out / "progress.csv");
    f << "iteration,env_steps,elapsed_s,mean_reward,episodes,success_rate,approx_kl,learning_rate,explained_variance\n"
      << "1,100,10,1.0,32,0.5,0.01,1e-5,0.5\n2,200,50,3.0,0,nan,0.03,1e-5,0.7\n"
      << "3,300,70,2.0,32,0.25,0.02,2e-5,0.8\n4,400,130,4.0,16,1.0,0.02,2e-5,0.9\n";
  }
  int rc = 0;
  std::string log = run(kRoot + "/scripts/curve_table.py " + out.string() + " " + (out / "t1.csv").string() + " --minutes 1", rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_EQ(slurp(out / "t1.csv"),
            "minute_from,minute_to,iteration,env_steps,episodes,success_rate,mean_reward,approx_kl,learning_rate,"
            "explained_variance\n"
            "0,1,2,200,32,0.5,2,0.02,1e-05,0.6\n"
            "1,2,3,300,32,0.25,2,0.02,2e-05,0.8\n"
            "2,3,4,400,16,1,4,0.02,2e-05,0.9\n");
  log = run(kRoot + "/scripts/curve_table.py " + out.string() + " " + (out / "t2.csv").string() + " --minutes 2", rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(slurp(out / "t2.csv").find("\n0,2,3,300,64,0.375,2,"), std::string::npos) << slurp(out / "t2.csv");
  // By env-steps: an iteration ending on a bound (200) closes its interval; the end's minute
  // takes the place of the env-steps column.
  log = run(kRoot + "/scripts/curve_table.py " + out.string() + " " + (out / "t4.csv").string() + " --env-steps 200", rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_EQ(slurp(out / "t4.csv"),
            "env_steps_from,env_steps_to,iteration,minute,episodes,success_rate,mean_reward,approx_kl,learning_rate,"
            "explained_variance\n"
            "0,200,2,0.833333,32,0.5,2,0.02,1e-05,0.6\n"
            "200,400,4,2.16667,48,0.5,3,0.02,2e-05,0.85\n");
  // Both cuts at once, or an interval under one env-step, are refused without writing.
  log = run(kRoot + "/scripts/curve_table.py " + out.string() + " " + (out / "t5.csv").string() +
                " --minutes 1 --env-steps 200", rc);
  EXPECT_NE(rc, 0);
  EXPECT_NE(log.find("not allowed with argument"), std::string::npos) << log;
  log = run(kRoot + "/scripts/curve_table.py " + out.string() + " " + (out / "t5.csv").string() + " --env-steps 0", rc);
  EXPECT_NE(rc, 0);
  EXPECT_NE(log.find("--env-steps must be >= 1"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "t5.csv"));
  // Two workers (train.launch objects:=): each worker's success, weighted by its own episodes.
  fs::create_directories(out / "two");
  {
    std::ofstream f(out / "two" / "progress.csv");
    f << "iteration,env_steps,elapsed_s,mean_reward,episodes,success_rate,approx_kl,learning_rate,explained_variance,"
         "episodes_sim_a,success_sim_a,episodes_sim_b,success_sim_b\n"
      << "1,100,10,1.0,30,0.4,0.01,1e-5,0.5,10,1.0,20,0.1\n2,200,50,3.0,10,0.5,0.03,1e-5,0.7,0,nan,10,0.5\n";
  }
  log = run(kRoot + "/scripts/curve_table.py " + (out / "two").string() + " " + (out / "t6.csv").string() + " --minutes 1", rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_EQ(slurp(out / "t6.csv"),
            "minute_from,minute_to,iteration,env_steps,episodes,success_rate,mean_reward,approx_kl,learning_rate,"
            "explained_variance,success_sim_a,success_sim_b\n"
            "0,1,2,200,40,0.425,2,0.02,1e-05,0.6,1,0.233333\n");
  EXPECT_NE(log.find("sim_a 1.00, sim_b 0.23"), std::string::npos) << log;
  // curve_line.py (seed_pairs.sh's table): one column on a line, an empty interval as '-', and a
  // last interval of one iteration against a median of 100 left out, and said so.
  {
    std::ofstream(out / "sliver.csv") << "minute_from,minute_to,iteration,env_steps,episodes,success_rate\n"
                                      << "0,5,100,1,10,0.1\n5,10,200,2,0,\n10,15,300,3,10,0.333\n15,20,301,4,1,0.94\n";
  }
  log = run(kRoot + "/scripts/curve_line.py " + (out / "sliver.csv").string(), rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("0.10, -, 0.33\n"), std::string::npos) << log;
  EXPECT_EQ(log.find("0.94"), std::string::npos) << log;
  EXPECT_NE(log.find("last interval left out (1 iteration, against a median of 100)"), std::string::npos) << log;
  log = run(kRoot + "/scripts/curve_line.py " + (out / "t6.csv").string() + " success_sim_b", rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_EQ(log, "0.23\n");
  // A CSV that is not trainer_node's names the missing column and writes nothing.
  { std::ofstream(out / "bad.csv") << "a,b\n1,2\n"; }
  log = run(kRoot + "/scripts/curve_table.py " + (out / "bad.csv").string() + " " + (out / "t3.csv").string(), rc);
  EXPECT_NE(rc, 0);
  EXPECT_NE(log.find("no column 'elapsed_s'"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "t3.csv"));
  fs::remove_all(out);
}

TEST(PlotTraining, DrawsRunsAndCurveTablesAgainstMinutesOrEnvSteps) {
  const fs::path out = freshDir("plot");
  fs::create_directories(out);
  {
    std::ofstream f(out / "progress.csv");
    f << "iteration,env_steps,elapsed_s,mean_reward,episodes,success_rate\n"
      << "1,100,10,1.0,32,0.5\n2,200,50,3.0,0,nan\n3,300,70,2.0,32,0.25\n";
  }
  int rc = 0;
  for (const std::string flag : {"", " --env-steps"}) {
    const fs::path png = out / (flag.empty() ? "by_minutes.png" : "by_steps.png");
    std::string log = run(kRoot + "/scripts/plot_training.py" + flag + " " + png.string() + " " + out.string() + "=run", rc);
    ASSERT_EQ(rc, 0) << log;
    EXPECT_EQ(slurp(png).substr(1, 3), "PNG") << flag;
  }
  // A curve table of curve_table.py (as in docs/results/) draws beside a run; a CSV that is
  // neither names the missing column and writes no figure.
  {
    std::ofstream f(out / "curve.csv");
    f << "minute_from,minute_to,iteration,env_steps,episodes,success_rate,mean_reward,approx_kl,learning_rate,"
         "explained_variance\n0,5,2,200,32,0.5,2,0.02,1e-05,0.6\n5,10,3,300,0,,2,0.02,2e-05,0.8\n";
  }
  std::string log = run(kRoot + "/scripts/plot_training.py --env-steps " + (out / "table.png").string() + " " +
                            (out / "curve.csv").string() + "=committed " + out.string() + "=run", rc);
  ASSERT_EQ(rc, 0) << log;
  EXPECT_TRUE(isPng(out / "table.png")) << log;
  EXPECT_EQ(log.find("left out"), std::string::npos) << log;
  // A table whose last interval is one iteration past the budget (against 100 per interval) draws
  // without it and says so; a last interval of 40 iterations, a real part interval, is drawn.
  for (const std::string last : {"301", "340"}) {
    std::ofstream f(out / "sliver.csv");
    f << "minute_from,minute_to,iteration,env_steps,episodes,success_rate,mean_reward,approx_kl,learning_rate,"
         "explained_variance\n0,5,100,200,32,0.5,2,0.02,1e-05,0.6\n5,10,200,400,32,0.6,3,0.02,1e-05,0.7\n"
         "10,15,300,600,32,0.7,4,0.02,1e-05,0.8\n15,20," << last << ",700,8,0.5,1,0.02,1e-05,0.8\n";
    f.close();
    log = run(kRoot + "/scripts/plot_training.py " + (out / "sliver.png").string() + " " +
                  (out / "sliver.csv").string(), rc);
    ASSERT_EQ(rc, 0) << log;
    EXPECT_TRUE(isPng(out / "sliver.png")) << log;
    if (last == "301")
      EXPECT_NE(log.find("left out its last interval, a run's final seconds (1 iteration, against a median of 100)"),
                std::string::npos) << log;
    else
      EXPECT_EQ(log.find("left out"), std::string::npos) << log;
  }
  { std::ofstream(out / "bad.csv") << "a,b\n1,2\n"; }
  log = run(kRoot + "/scripts/plot_training.py " + (out / "bad.png").string() + " " + (out / "bad.csv").string(), rc);
  EXPECT_NE(rc, 0);
  EXPECT_NE(log.find("no column 'env_steps'"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "bad.png"));
  // No run named: the usage, and no figure.
  log = run(kRoot + "/scripts/plot_training.py --env-steps " + (out / "none.png").string(), rc);
  EXPECT_NE(rc, 0);
  EXPECT_NE(log.find("usage: scripts/plot_training.py"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out / "none.png"));
  fs::remove_all(out);
}

TEST(FreePort, SkipsAListeningMasterAndAPortAnotherScriptHolds) {
  // A listening socket stands for a running master.
  const int sock = ::socket(AF_INET, SOCK_STREAM, 0);
  ASSERT_GE(sock, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  ASSERT_EQ(::bind(sock, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  ASSERT_EQ(::listen(sock, 16), 0);   // never accepts: the backlog holds the probes' connections
  socklen_t len = sizeof addr;
  ASSERT_EQ(::getsockname(sock, reinterpret_cast<sockaddr*>(&addr), &len), 0);
  const int busy = ntohs(addr.sin_port);
  const fs::path locks = freshDir("ports");
  fs::create_directories(locks);
  const std::string sh = "TMPDIR=" + locks.string() + " bash -c 'source " + kRoot + "/scripts/free_port.sh; ";
  int rc = 0;
  // From the busy port up: not the busy one. Twice in one shell (the first still held): two ports.
  std::string out = run(sh + "hs_free_port " + std::to_string(busy) + "; a=$HS_PORT; hs_free_port " +
                            std::to_string(busy) + "; echo $a $HS_PORT'", rc);
  ASSERT_EQ(rc, 0) << out;
  int a = 0, b = 0;
  std::istringstream(out) >> a >> b;
  EXPECT_GT(a, busy) << out;
  EXPECT_GT(b, a) << out;
  // A shell that has exited holds nothing: the next one gets the first free port again.
  out = run(sh + "hs_free_port " + std::to_string(busy) + "; echo $HS_PORT'", rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_EQ(std::stoi(out), a) << out;
  ::close(sock);
  // With the master gone, its port is free.
  out = run(sh + "hs_free_port " + std::to_string(busy) + "; echo $HS_PORT'", rc);
  ASSERT_EQ(rc, 0) << out;
  EXPECT_EQ(std::stoi(out), busy) << out;
  fs::remove_all(locks);
}
