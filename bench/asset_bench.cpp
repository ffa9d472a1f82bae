// Asset-loading benchmark (issue 5): how long an OBJ takes to become GPU-ready with Teardrop's
// loader, next to tinyobjloader's plain LoadObj, the binary mesh cache, and the floor of merely
// reading the same bytes into fresh memory. docs/asset-loading.md has the method and results.
//   build/native/bin/teardrop-asset-bench [--obj FILE.obj] [--scale S] [--runs N]
//                                         [--json OUT.json] [--keep DIR]
// Method: without --obj the generated city (--scale, default 1) is written to a temporary
// folder (or DIR with --keep) first, and both caches are written once from it. Every file is
// read once untimed, so all runs see a warm page cache. Each case then runs N times, run by run
// across the cases so drift on the machine hits all alike, each time in a forked child: peak
// memory comes from the child's own ru_maxrss (wait4) minus its resident size before the case,
// so one case's peak never hides another's. Wall and CPU time are taken inside the child around
// the case alone (not fork, not exit). Medians and minima of the N runs.
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/utsname.h>
#include <sys/wait.h>
#include <tiny_obj_loader.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <istream>
#include <map>
#include <string>
#include <vector>

#include "citygen/CityGenerator.h"
#include "assets/MeshCache.h"
#include "assets/ObjLoader.h"
#include "core/Clock.h"
#include "core/Image.h"
#include "core/MappedFile.h"
#include "core/Json.h"

namespace {

using namespace td;

constexpr double kMB = 1e6;  // sizes are decimal megabytes, as ObjLoadReport prints them

// The targets of issue 5, with the reason each is the bar.
constexpr double kObjVsTinyobjLimit = 1.5;  // GPU-ready output may cost at most 1.5x a bare parse
constexpr double kCacheVsFloorLimit = 2.0;  // a cache load at most 2x reading its bytes
constexpr double kCacheVsObjSizeLimit = 1.0;  // a cache must not be bigger than its source
constexpr double kPeakVsGpuLimit = 2.0;  // while loading, at most 2x what ends up on the GPU

// What a child sends back through its pipe: plain bytes, no pointers.
struct CaseResult {
  bool ok = false;
  char error[512] = {};
  double wallMs = 0, cpuMs = 0, userMs = 0, sysMs = 0;
  uint64_t baselineRssBytes = 0;
  uint64_t gpuBytes = 0, vertices = 0, triangles = 0, shapes = 0, chunks = 0, positions = 0;
  double readMs = 0, parseMs = 0, buildMs = 0, chunkMs = 0, packMs = 0, cacheMs = 0;
};

struct ChildRun {
  CaseResult result;
  uint64_t peakRssBytes = 0;  // the child's ru_maxrss
  double peakExtraBytes() const {
    return double(peakRssBytes) - double(result.baselineRssBytes);
  }
};

void setError(CaseResult& r, const std::string& message) {
  std::snprintf(r.error, sizeof r.error, "%s", message.c_str());
}

uint64_t residentBytes() {
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (!f) return 0;
  unsigned long long size = 0, resident = 0;
  const int n = std::fscanf(f, "%llu %llu", &size, &resident);
  std::fclose(f);
  return n == 2 ? uint64_t(resident) * uint64_t(sysconf(_SC_PAGESIZE)) : 0;
}

double cpuMsNow() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

double ms(const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) / 1e3; }

// Runs `body` once in a forked child, timed there, and collects its result and peak RSS. What
// the body allocates for its output stays alive until the child exits, so the peak includes
// the result and the timing excludes tearing it down.
bool runInChild(const std::function<bool(CaseResult&)>& body, ChildRun& run, std::string& error) {
  int fds[2];
  if (pipe(fds) != 0) {
    error = std::string("pipe: ") + std::strerror(errno);
    return false;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) {
    error = std::string("fork: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return false;
  }
  if (pid == 0) {
    ::close(fds[0]);
    CaseResult r;
    r.baselineRssBytes = residentBytes();
    const int64_t wallStart = monotonicNs();
    const double cpuStart = cpuMsNow();
    rusage before{}, after{};
    getrusage(RUSAGE_SELF, &before);
    r.ok = body(r);
    getrusage(RUSAGE_SELF, &after);
    r.cpuMs = cpuMsNow() - cpuStart;
    r.wallMs = double(monotonicNs() - wallStart) / 1e6;
    // System time is mostly page faults: first touch of fresh memory (see the THP setting).
    r.userMs = ms(after.ru_utime) - ms(before.ru_utime);
    r.sysMs = ms(after.ru_stime) - ms(before.ru_stime);
    const char* p = reinterpret_cast<const char*>(&r);
    size_t left = sizeof r;
    while (left > 0) {
      const ssize_t n = ::write(fds[1], p, left);
      if (n <= 0) _exit(3);
      p += n;
      left -= size_t(n);
    }
    _exit(0);  // no destructors: the case's output dies with the process
  }
  ::close(fds[1]);
  char* p = reinterpret_cast<char*>(&run.result);
  size_t got = 0;
  while (got < sizeof run.result) {
    const ssize_t n = ::read(fds[0], p + got, sizeof run.result - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += size_t(n);
  }
  ::close(fds[0]);
  int status = 0;
  rusage usage{};
  while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    error = std::string("the child was killed by signal ") + std::to_string(WTERMSIG(status)) +
            (WTERMSIG(status) == SIGKILL ? " (out of memory?)" : "");
    return false;
  }
  if (got != sizeof run.result || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    error = "the child exited with status " + std::to_string(WEXITSTATUS(status));
    return false;
  }
  if (!run.result.ok) {
    error = run.result.error;
    return false;
  }
  run.peakRssBytes = uint64_t(usage.ru_maxrss) * 1024;  // Linux reports KiB
  return true;
}

uint64_t fileBytes(const std::string& path) {
  struct stat st{};
  return stat(path.c_str(), &st) == 0 ? uint64_t(st.st_size) : 0;
}

// open + read() into a fresh allocation of the file's size (read() writes, so faults in, every
// page), then free: the least any loader that owns its bytes must pay. With `hugePages` the
// buffer is 2 MiB aligned and madvise(MADV_HUGEPAGE)d, which is what THP "madvise" asks for:
// a diagnostic of what first touch costs with 4 KiB pages.
bool readFloor(const std::string& path, CaseResult& r, bool hugePages = false) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) {
    setError(r, path + ": cannot open: " + std::strerror(errno));
    return false;
  }
  struct stat st{};
  fstat(fd, &st);
  const size_t size = size_t(st.st_size);
  constexpr size_t kHugePage = size_t(2) << 20;
  const size_t capacity = hugePages ? (size / kHugePage + 1) * kHugePage : (size ? size : 1);
  char* buffer = static_cast<char*>(hugePages ? std::aligned_alloc(kHugePage, capacity)
                                              : std::malloc(capacity));
  if (!buffer) {
    ::close(fd);
    setError(r, path + ": out of memory");
    return false;
  }
  if (hugePages) madvise(buffer, capacity, MADV_HUGEPAGE);
  size_t got = 0;
  while (got < size) {
    const ssize_t n = ::read(fd, buffer + got, size - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += size_t(n);
  }
  ::close(fd);
  std::free(buffer);
  if (got != size) {
    setError(r, path + ": short read");
    return false;
  }
  return true;
}

// Untimed: pulls the file into the page cache through a small buffer (no big allocation in the
// parent, whose resident size every child inherits) and returns the resident fraction after.
double warmPageCache(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) return 0;
  std::vector<char> chunk(1 << 20);
  while (::read(fd, chunk.data(), chunk.size()) > 0) {
  }
  const size_t size = size_t(fileBytes(path));
  double resident = 0;
  if (size > 0) {
    void* map = mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
    if (map != MAP_FAILED) {
      const size_t page = size_t(sysconf(_SC_PAGESIZE));
      std::vector<unsigned char> in((size + page - 1) / page);
      if (mincore(map, size, in.data()) == 0) {
        size_t n = 0;
        for (unsigned char c : in) n += c & 1;
        resident = double(n) / double(in.size());
      }
      munmap(map, size);
    }
  }
  ::close(fd);
  return resident;
}

void copyStages(const ObjLoadReport& rep, CaseResult& r) {
  r.gpuBytes = rep.gpuBytes;
  r.vertices = rep.vertices;
  r.triangles = rep.triangles;
  r.shapes = rep.shapes;
  r.chunks = rep.chunks;
  r.positions = rep.positions;
  r.readMs = rep.readMs;
  r.parseMs = rep.parseMs;
  r.buildMs = rep.buildMs;
  r.chunkMs = rep.chunkMs;
  r.packMs = rep.packMs;
  r.cacheMs = rep.cacheMs;
}

bool tinyobjLoad(const std::string& objPath, CaseResult& r) {
  // Heap-allocated and never freed: the child exits right after (see runInChild).
  auto* attrib = new tinyobj::attrib_t;
  auto* shapes = new std::vector<tinyobj::shape_t>;
  auto* materials = new std::vector<tinyobj::material_t>;
  std::string warn, err;
  const std::string mtlDir = std::filesystem::path(objPath).parent_path().string() + "/";
  if (!tinyobj::LoadObj(attrib, shapes, materials, &warn, &err, objPath.c_str(), mtlDir.c_str(),
                        /*triangulate=*/true)) {
    setError(r, objPath + ": tinyobj::LoadObj failed: " + err);
    return false;
  }
  r.positions = attrib->vertices.size() / 3;
  r.shapes = shapes->size();
  for (const tinyobj::shape_t& s : *shapes) r.triangles += s.mesh.indices.size() / 3;
  return true;
}

// A std::streambuf over bytes in memory, as the loader feeds tinyobjloader its mapped file.
class MemoryStreambuf : public std::streambuf {
 public:
  MemoryStreambuf(const uint8_t* data, size_t size) {
    char* p = const_cast<char*>(reinterpret_cast<const char*>(data));
    setg(p, p, p + size);
  }
};

// Diagnostic, not a target: tinyobjloader's callback parser over the mapped OBJ with no
// callbacks, i.e. the tokenising that loadObjPacked's parse stage contains before any of
// Teardrop's own per-corner work.
bool tinyobjCallbackNoop(const std::string& objPath, CaseResult& r) {
  std::string error;
  std::shared_ptr<const MappedFile> file = MappedFile::open(objPath, error);
  if (!file) {
    setError(r, error);
    return false;
  }
  MemoryStreambuf buf(file->data(), file->size());
  std::istream in(&buf);
  tinyobj::callback_t none;
  std::string warn, err;
  tinyobj::LoadObjWithCallback(in, none, nullptr, nullptr, &warn, &err);
  return true;
}

bool teardropObj(const std::string& objPath, VertexEncoding encoding, CaseResult& r) {
  ObjLoadOptions options;
  options.encoding = encoding;
  auto* mesh = new PackedMesh;  // never freed: see runInChild
  std::string error;
  ObjLoadReport rep;
  if (!loadObjPacked(objPath, options, *mesh, error, &rep)) {
    setError(r, error);
    return false;
  }
  copyStages(rep, r);
  return true;
}

bool teardropCache(const std::string& cachePath, CaseResult& r) {
  auto* mesh = new PackedMesh;  // never freed: see runInChild
  std::string error;
  ObjLoadReport rep;
  if (!readMeshCache(cachePath, *mesh, error, &rep)) {
    setError(r, error);
    return false;
  }
  copyStages(rep, r);
  return true;
}

struct Case {
  std::string name, file, what;
  std::function<bool(CaseResult&)> body;
  std::vector<ChildRun> runs;
};

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

template <typename F>
std::vector<double> collect(const Case& c, F field) {
  std::vector<double> v;
  for (const ChildRun& r : c.runs) v.push_back(field(r));
  return v;
}

double wallMedian(const Case& c) {
  return median(collect(c, [](const ChildRun& r) { return r.result.wallMs; }));
}
double wallMin(const Case& c) {
  const auto v = collect(c, [](const ChildRun& r) { return r.result.wallMs; });
  return v.empty() ? 0 : *std::min_element(v.begin(), v.end());
}
double cpuMedian(const Case& c) {
  return median(collect(c, [](const ChildRun& r) { return r.result.cpuMs; }));
}
double sysMedian(const Case& c) {
  return median(collect(c, [](const ChildRun& r) { return r.result.sysMs; }));
}
double cpuMin(const Case& c) {
  const auto v = collect(c, [](const ChildRun& r) { return r.result.cpuMs; });
  return v.empty() ? 0 : *std::min_element(v.begin(), v.end());
}
// The largest of the runs: a peak is a bound, so the worst run is the honest one.
double peakExtra(const Case& c) {
  const auto v = collect(c, [](const ChildRun& r) { return r.peakExtraBytes(); });
  return v.empty() ? 0 : *std::max_element(v.begin(), v.end());
}

std::string firstLineWith(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) {
      const size_t colon = line.find(':');
      std::string v = colon == std::string::npos ? line : line.substr(colon + 1);
      while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.erase(v.begin());
      return v;
    }
  return "";
}

std::string readLine(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

// "always [madvise] never" -> "madvise".
std::string bracketed(const std::string& s) {
  const size_t a = s.find('['), b = s.find(']');
  return a != std::string::npos && b != std::string::npos && b > a ? s.substr(a + 1, b - a - 1) : s;
}

struct Machine {
  std::string cpu, kernel, thpEnabled, thpDefrag, loadAverage;
  long cores = 0;
  uint64_t memoryBytes = 0;
  long pageBytes = 0;
};

Machine describeMachine() {
  Machine m;
  m.cpu = firstLineWith("/proc/cpuinfo", "model name");
  m.cores = sysconf(_SC_NPROCESSORS_ONLN);
  m.memoryBytes = uint64_t(std::strtoull(firstLineWith("/proc/meminfo", "MemTotal").c_str(),
                                         nullptr, 10)) * 1024;
  m.pageBytes = sysconf(_SC_PAGESIZE);
  m.thpEnabled = bracketed(readLine("/sys/kernel/mm/transparent_hugepage/enabled"));
  m.thpDefrag = bracketed(readLine("/sys/kernel/mm/transparent_hugepage/defrag"));
  m.loadAverage = readLine("/proc/loadavg");  // others' work on the cores skews wall times
  utsname u{};
  if (uname(&u) == 0) m.kernel = std::string(u.sysname) + " " + u.release;
  return m;
}

struct Target {
  std::string name, rule;
  double value = 0, limit = 0;
  bool met() const { return value <= limit; }
};

int usage(const char* message) {
  if (message) std::fprintf(stderr, "teardrop-asset-bench: %s\n", message);
  std::fprintf(message ? stderr : stdout,
               "usage: teardrop-asset-bench [--obj FILE.obj] [--scale S] [--runs N] "
               "[--json OUT.json] [--keep DIR]\n"
               "  without --obj, generates the city at --scale (default 1) into a temporary "
               "folder (or DIR, kept)\n");
  return message ? 2 : 0;
}

// Removes the temporary folder on every way out of main.
struct TempDir {
  std::string path;
  bool remove = false;
  ~TempDir() {
    if (!remove || path.empty()) return;
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string objPath, jsonPath, keepDir;
  double scale = 1.0;
  int runs = 3;
  for (int i = 1; i < argc; ++i) {
    const std::string f = argv[i];
    if (f == "--help" || f == "-h") return usage(nullptr);
    if (i + 1 >= argc) return usage((f + " needs a value").c_str());
    const std::string v = argv[++i];
    char* end = nullptr;
    if (f == "--obj") {
      objPath = v;
    } else if (f == "--json") {
      jsonPath = v;
    } else if (f == "--keep") {
      keepDir = v;
    } else if (f == "--scale") {
      scale = std::strtod(v.c_str(), &end);
      if (*end || !(scale > 0.0 && scale <= kMaxCityScale))
        return usage(("--scale must be in (0, " + std::to_string(kMaxCityScale) + "]").c_str());
    } else if (f == "--runs") {
      runs = int(std::strtol(v.c_str(), &end, 10));
      if (*end || runs < 1 || runs > 100) return usage("--runs must be 1..100");
    } else {
      return usage(("unknown option " + f).c_str());
    }
  }

  TempDir work;
  if (!keepDir.empty()) {
    work.path = keepDir;
    std::error_code ec;
    std::filesystem::create_directories(keepDir, ec);
    if (ec) {
      std::fprintf(stderr, "teardrop-asset-bench: %s: %s\n", keepDir.c_str(), ec.message().c_str());
      return 1;
    }
  } else {
    std::string pattern = (std::filesystem::temp_directory_path() / "teardrop-asset-bench-XXXXXX");
    if (!mkdtemp(pattern.data())) {
      std::fprintf(stderr, "teardrop-asset-bench: mkdtemp: %s\n", std::strerror(errno));
      return 1;
    }
    work.path = pattern;
    work.remove = true;
  }

  const Machine machine = describeMachine();
  std::printf("machine: %s, %ld cores, %.1f GB memory, %s, page %ld B\n", machine.cpu.c_str(),
              machine.cores, double(machine.memoryBytes) / 1e9, machine.kernel.c_str(),
              machine.pageBytes);
  std::printf("transparent huge pages: enabled [%s], defrag [%s]\n", machine.thpEnabled.c_str(),
              machine.thpDefrag.c_str());
  std::printf("load average at start: %s\n", machine.loadAverage.c_str());
  const char* tunables = std::getenv("GLIBC_TUNABLES");  // glibc.malloc.hugetlb=1 changes malloc
  std::printf("GLIBC_TUNABLES: %s\n", tunables ? tunables : "(unset)");
  std::printf("work folder: %s%s\n", work.path.c_str(), work.remove ? " (removed at the end)" : "");

  std::string error;
  ChildRun prep;
  CityStats cityStats;
  bool generated = false;
  if (objPath.empty()) {
    objPath = work.path + "/city.obj";
    std::printf("generating the city at scale %g ...\n", scale);
    const std::string dir = work.path;
    const double cityScale = scale;
    // In a child, so the generator's grids never count towards the parent's resident size,
    // which every case's child inherits.
    if (!runInChild(
            [&](CaseResult& r) {
              std::string e;
              CityStats s;
              if (!generateCity(CityOptions{cityScale, 1}, dir, &s, e)) {
                setError(r, e);
                return false;
              }
              r.positions = s.positions;
              r.triangles = s.triangles;
              return true;
            },
            prep, error)) {
      std::fprintf(stderr, "teardrop-asset-bench: gen-city: %s\n", error.c_str());
      return 1;
    }
    cityStats.positions = prep.result.positions;
    cityStats.triangles = prep.result.triangles;
    generated = true;
    std::printf("  %.1f s, %llu positions, %llu triangles, peak %.0f MB\n",
                prep.result.wallMs / 1e3, (unsigned long long)cityStats.positions,
                (unsigned long long)cityStats.triangles, prep.peakExtraBytes() / kMB);
  }
  const uint64_t objBytes = fileBytes(objPath);
  if (objBytes == 0) {
    std::fprintf(stderr, "teardrop-asset-bench: %s: missing or empty\n", objPath.c_str());
    return 1;
  }

  const std::string cacheExact = work.path + "/bench-exact.tdmesh";
  const std::string cacheCompact = work.path + "/bench-compact.tdmesh";
  for (const auto& [path, encoding] : {std::pair{cacheExact, VertexEncoding::Exact},
                                       std::pair{cacheCompact, VertexEncoding::Compact}}) {
    const std::string cachePath = path;
    const VertexEncoding enc = encoding;
    std::printf("writing %s cache %s ...\n", encodingName(enc), cachePath.c_str());
    if (!runInChild(
            [&](CaseResult& r) {
              ObjLoadOptions options;
              options.encoding = enc;
              PackedMesh mesh;
              ObjLoadReport rep;
              std::string e;
              if (!loadObjPacked(objPath, options, mesh, e, &rep) ||
                  !writeMeshCache(cachePath, mesh, rep, e)) {
                setError(r, e);
                return false;
              }
              return true;
            },
            prep, error)) {
      std::fprintf(stderr, "teardrop-asset-bench: %s\n", error.c_str());
      return 1;
    }
  }
  const uint64_t exactBytes = fileBytes(cacheExact), compactBytes = fileBytes(cacheCompact);

  std::printf("warming the page cache:");
  std::map<std::string, double> resident;
  for (const std::string& f : {objPath, cacheExact, cacheCompact}) {
    resident[f] = warmPageCache(f);
    std::printf(" %s %.0f%% resident;", std::filesystem::path(f).filename().c_str(),
                100.0 * resident[f]);
  }
  std::printf("\n");

  std::vector<Case> cases;
  cases.push_back({"tinyobj_loadobj", objPath, "tinyobj::LoadObj (triangulate) of the OBJ",
                   [&](CaseResult& r) { return tinyobjLoad(objPath, r); }, {}});
  cases.push_back({"teardrop_obj_exact", objPath, "loadObjPacked, Exact: OBJ to GPU-ready",
                   [&](CaseResult& r) { return teardropObj(objPath, VertexEncoding::Exact, r); },
                   {}});
  cases.push_back({"teardrop_obj_compact", objPath, "loadObjPacked, Compact: OBJ to GPU-ready",
                   [&](CaseResult& r) { return teardropObj(objPath, VertexEncoding::Compact, r); },
                   {}});
  cases.push_back({"teardrop_cache_exact", cacheExact, "readMeshCache of the Exact cache",
                   [&](CaseResult& r) { return teardropCache(cacheExact, r); }, {}});
  cases.push_back({"teardrop_cache_compact", cacheCompact, "readMeshCache of the Compact cache",
                   [&](CaseResult& r) { return teardropCache(cacheCompact, r); }, {}});
  cases.push_back({"tinyobj_callback_noop", objPath,
                   "diagnostic: tinyobj::LoadObjWithCallback, no callbacks, over the mapped OBJ",
                   [&](CaseResult& r) { return tinyobjCallbackNoop(objPath, r); }, {}});
  cases.push_back({"read_floor_obj", objPath, "open + read() of the OBJ into fresh memory",
                   [&](CaseResult& r) { return readFloor(objPath, r); }, {}});
  cases.push_back({"read_floor_obj_hugepages", objPath,
                   "diagnostic: read_floor_obj into a madvise(MADV_HUGEPAGE) buffer",
                   [&](CaseResult& r) { return readFloor(objPath, r, true); }, {}});
  cases.push_back({"read_floor_cache_exact", cacheExact, "open + read() of the Exact cache",
                   [&](CaseResult& r) { return readFloor(cacheExact, r); }, {}});
  cases.push_back({"read_floor_cache_compact", cacheCompact, "open + read() of the Compact cache",
                   [&](CaseResult& r) { return readFloor(cacheCompact, r); }, {}});

  for (int run = 0; run < runs; ++run) {
    std::printf("run %d/%d:", run + 1, runs);
    for (Case& c : cases) {
      ChildRun r;
      if (!runInChild(c.body, r, error)) {
        std::fprintf(stderr, "\nteardrop-asset-bench: %s: %s\n", c.name.c_str(), error.c_str());
        return 1;
      }
      c.runs.push_back(r);
      std::printf(" %s %.0f ms;", c.name.c_str(), r.result.wallMs);
      std::fflush(stdout);
    }
    std::printf("\n");
  }

  auto byName = [&](const std::string& n) -> const Case& {
    for (const Case& c : cases)
      if (c.name == n) return c;
    return cases.front();
  };
  const Case& tiny = byName("tinyobj_loadobj");
  const Case& objExact = byName("teardrop_obj_exact");
  const Case& objCompact = byName("teardrop_obj_compact");
  const Case& cacheEx = byName("teardrop_cache_exact");
  const Case& cacheCo = byName("teardrop_cache_compact");
  const Case& floorEx = byName("read_floor_cache_exact");
  const Case& floorCo = byName("read_floor_cache_compact");
  const CaseResult& ex = objExact.runs.front().result;
  const CaseResult& co = objCompact.runs.front().result;

  std::printf("\nOBJ %s: %.1f MB, %llu positions, %llu vertices, %llu triangles, %llu shapes, "
              "%llu chunks\n",
              objPath.c_str(), double(objBytes) / kMB, (unsigned long long)ex.positions,
              (unsigned long long)ex.vertices, (unsigned long long)ex.triangles,
              (unsigned long long)ex.shapes, (unsigned long long)ex.chunks);
  std::printf("tinyobj: %llu positions, %llu triangles, %llu shapes\n",
              (unsigned long long)tiny.runs.front().result.positions,
              (unsigned long long)tiny.runs.front().result.triangles,
              (unsigned long long)tiny.runs.front().result.shapes);
  std::printf("caches: exact %.1f MB (%.2fx the OBJ), compact %.1f MB (%.2fx the OBJ)\n",
              double(exactBytes) / kMB, double(exactBytes) / double(objBytes),
              double(compactBytes) / kMB, double(compactBytes) / double(objBytes));
  std::printf("page cache: warm (every file read once untimed before the runs); %d runs per "
              "case, each in a forked child; MB = 10^6 bytes\n\n",
              runs);

  std::printf("%-25s %10s %10s %10s %10s %9s %12s %9s %8s\n", "case", "wall med", "wall min",
              "cpu med", "sys med", "MB/s", "peak extra", "GPU-ready", "peak/GPU");
  for (const Case& c : cases) {
    const uint64_t gpu = c.runs.front().result.gpuBytes;
    const double mbps = double(fileBytes(c.file)) / kMB / (wallMedian(c) / 1e3);
    char gpuText[32] = "-", ratioText[32] = "-";
    if (gpu) {
      std::snprintf(gpuText, sizeof gpuText, "%.1f MB", double(gpu) / kMB);
      std::snprintf(ratioText, sizeof ratioText, "%.2f", peakExtra(c) / double(gpu));
    }
    std::printf("%-25s %7.0f ms %7.0f ms %7.0f ms %7.0f ms %9.0f %9.1f MB %9s %8s\n",
                c.name.c_str(), wallMedian(c), wallMin(c), cpuMedian(c), sysMedian(c), mbps,
                peakExtra(c) / kMB, gpuText, ratioText);
  }

  auto stageMedian = [](const Case& c, double CaseResult::*field) {
    return median(collect(c, [field](const ChildRun& r) { return r.result.*field; }));
  };
  std::printf("\nstages (medians, ms)      %8s %8s %8s %8s %8s %8s %8s\n", "read", "parse",
              "normals", "chunks", "pack", "cache", "total");
  for (const Case* c : {&objExact, &objCompact, &cacheEx, &cacheCo}) {
    std::printf("%-25s %8.0f %8.0f %8.0f %8.0f %8.0f %8.0f %8.0f\n", c->name.c_str(),
                stageMedian(*c, &CaseResult::readMs), stageMedian(*c, &CaseResult::parseMs),
                stageMedian(*c, &CaseResult::buildMs), stageMedian(*c, &CaseResult::chunkMs),
                stageMedian(*c, &CaseResult::packMs), stageMedian(*c, &CaseResult::cacheMs),
                wallMedian(*c));
  }

  std::vector<Target> targets = {
      {"obj_exact_vs_tinyobj", "teardrop_obj_exact / tinyobj_loadobj, wall median",
       wallMedian(objExact) / wallMedian(tiny), kObjVsTinyobjLimit},
      {"obj_compact_vs_tinyobj", "teardrop_obj_compact / tinyobj_loadobj, wall median",
       wallMedian(objCompact) / wallMedian(tiny), kObjVsTinyobjLimit},
      {"cache_exact_vs_read_floor", "teardrop_cache_exact / read_floor_cache_exact, wall median",
       wallMedian(cacheEx) / wallMedian(floorEx), kCacheVsFloorLimit},
      {"cache_compact_vs_read_floor",
       "teardrop_cache_compact / read_floor_cache_compact, wall median",
       wallMedian(cacheCo) / wallMedian(floorCo), kCacheVsFloorLimit},
      {"cache_exact_size_vs_obj", "exact cache bytes / OBJ bytes",
       double(exactBytes) / double(objBytes), kCacheVsObjSizeLimit},
      {"cache_compact_size_vs_obj", "compact cache bytes / OBJ bytes",
       double(compactBytes) / double(objBytes), kCacheVsObjSizeLimit},
      {"peak_obj_exact", "teardrop_obj_exact peak extra / GPU-ready bytes",
       peakExtra(objExact) / double(ex.gpuBytes), kPeakVsGpuLimit},
      {"peak_obj_compact", "teardrop_obj_compact peak extra / GPU-ready bytes",
       peakExtra(objCompact) / double(co.gpuBytes), kPeakVsGpuLimit},
      {"peak_cache_exact", "teardrop_cache_exact peak extra / GPU-ready bytes",
       peakExtra(cacheEx) / double(cacheEx.runs.front().result.gpuBytes), kPeakVsGpuLimit},
      {"peak_cache_compact", "teardrop_cache_compact peak extra / GPU-ready bytes",
       peakExtra(cacheCo) / double(cacheCo.runs.front().result.gpuBytes), kPeakVsGpuLimit},
  };
  std::printf("\ntargets\n");
  int missed = 0;
  for (const Target& t : targets) {
    std::printf("  %-28s %6.2f <= %.2f  %s   (%s)\n", t.name.c_str(), t.value, t.limit,
                t.met() ? "met   " : "MISSED", t.rule.c_str());
    missed += t.met() ? 0 : 1;
  }
  std::printf("%d of %zu targets met\n", int(targets.size()) - missed, targets.size());
  // CPU time is less exposed to other work on the machine than wall time.
  const double cpuRatioExact = cpuMedian(objExact) / cpuMedian(tiny);
  const double cpuRatioCompact = cpuMedian(objCompact) / cpuMedian(tiny);
  std::printf("OBJ to GPU-ready / tinyobj LoadObj by CPU median: exact %.2f, compact %.2f\n",
              cpuRatioExact, cpuRatioCompact);
  const std::string loadAtEnd = readLine("/proc/loadavg");
  std::printf("load average at end: %s\n", loadAtEnd.c_str());

  if (!jsonPath.empty()) {
    JsonWriter j;
    j.beginObject();
    j.key("machine").beginObject().field("cpu", machine.cpu).field("cores", int64_t(machine.cores));
    j.field("memory_bytes", machine.memoryBytes).field("kernel", machine.kernel);
    j.field("page_bytes", int64_t(machine.pageBytes));
    j.field("transparent_hugepage_enabled", machine.thpEnabled);
    j.field("transparent_hugepage_defrag", machine.thpDefrag);
    j.field("glibc_tunables", tunables ? tunables : "");
    j.field("loadavg_start", machine.loadAverage).field("loadavg_end", loadAtEnd).endObject();
    j.field("page_cache", "warm").field("runs", runs).field("fork_per_run", true);
    j.field("mb", "1e6 bytes");
    j.key("source").beginObject().field("obj", objPath).field("obj_bytes", objBytes);
    j.field("generated", generated);
    if (generated) j.field("scale", scale).field("seed", 1);
    j.field("positions", ex.positions).field("vertices", ex.vertices);
    j.field("triangles", ex.triangles).field("shapes", ex.shapes).field("chunks", ex.chunks);
    j.field("cache_exact_bytes", exactBytes).field("cache_compact_bytes", compactBytes);
    j.key("page_cache_resident").beginObject();
    for (const auto& [f, v] : resident) j.field(std::filesystem::path(f).filename().string(), v);
    j.endObject().endObject();
    j.key("cases").beginArray();
    for (const Case& c : cases) {
      const CaseResult& first = c.runs.front().result;
      j.beginObject().field("name", c.name).field("measures", c.what).field("file", c.file);
      j.field("file_bytes", fileBytes(c.file));
      j.field("wall_ms_median", wallMedian(c)).field("wall_ms_min", wallMin(c));
      j.field("cpu_ms_median", cpuMedian(c)).field("cpu_ms_min", cpuMin(c));
      j.field("sys_ms_median", sysMedian(c));
      j.field("peak_extra_mb", peakExtra(c) / kMB);
      if (first.gpuBytes) {
        j.field("gpu_bytes", first.gpuBytes);
        j.field("peak_extra_vs_gpu", peakExtra(c) / double(first.gpuBytes));
      }
      j.key("wall_ms").beginArray();
      for (const ChildRun& r : c.runs) j.value(r.result.wallMs);
      j.endArray().key("cpu_ms").beginArray();
      for (const ChildRun& r : c.runs) j.value(r.result.cpuMs);
      j.endArray().key("sys_ms").beginArray();
      for (const ChildRun& r : c.runs) j.value(r.result.sysMs);
      j.endArray().key("peak_rss_bytes").beginArray();
      for (const ChildRun& r : c.runs) j.value(r.peakRssBytes);
      j.endArray().key("baseline_rss_bytes").beginArray();
      for (const ChildRun& r : c.runs) j.value(r.result.baselineRssBytes);
      j.endArray();
      if (c.name.rfind("teardrop_", 0) == 0) {
        j.key("stages_ms_median").beginObject();
        j.field("read", stageMedian(c, &CaseResult::readMs));
        j.field("parse", stageMedian(c, &CaseResult::parseMs));
        j.field("normals", stageMedian(c, &CaseResult::buildMs));
        j.field("chunks", stageMedian(c, &CaseResult::chunkMs));
        j.field("pack", stageMedian(c, &CaseResult::packMs));
        j.field("cache", stageMedian(c, &CaseResult::cacheMs)).endObject();
      }
      j.endObject();
    }
    j.endArray().key("targets").beginArray();
    for (const Target& t : targets) {
      j.beginObject().field("name", t.name).field("rule", t.rule).field("value", t.value);
      j.field("limit", t.limit).field("met", t.met()).endObject();
    }
    j.endArray();
    j.field("obj_exact_vs_tinyobj_cpu", cpuRatioExact);
    j.field("obj_compact_vs_tinyobj_cpu", cpuRatioCompact).endObject();
    const std::filesystem::path parent = std::filesystem::path(jsonPath).parent_path();
    std::error_code ec;
    if (!parent.empty()) std::filesystem::create_directories(parent, ec);
    if (!writeFileAtomic(jsonPath, j.str() + "\n", error)) {
      std::fprintf(stderr, "teardrop-asset-bench: %s\n", error.c_str());
      return 1;
    }
    std::printf("wrote %s\n", jsonPath.c_str());
  }
  return 0;
}
