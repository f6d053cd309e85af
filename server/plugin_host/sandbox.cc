#include "server/plugin_host/sandbox.h"

#include <dirent.h>
#include <fcntl.h>
#include <sched.h>
#include <seccomp.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>

#include "absl/strings/str_cat.h"

namespace trajbench::plugin_host {
namespace {

// fchmodat2 has the same number on every architecture but alpha; libseccomp 2.5.4 predates it.
#if defined(__x86_64__) || defined(__aarch64__)
constexpr int kFchmodat2Number = 452;
#else
constexpr int kFchmodat2Number = -1;
#endif

absl::Status Errno(const char* what) {
  return absl::InternalError(absl::StrCat("sandbox: ", what, ": ", std::strerror(errno)));
}

absl::Status SetLimit(int resource, rlim_t soft, rlim_t hard, const char* name) {
  const rlimit limit{soft, hard};
  if (setrlimit(resource, &limit) != 0) return Errno(name);
  return absl::OkStatus();
}

// Builds the filter rule by rule; the first failure is kept.
class FilterBuilder {
 public:
  explicit FilterBuilder(scmp_filter_ctx ctx) : ctx_(ctx) {}

  void Add(uint32_t action, int syscall, std::initializer_list<scmp_arg_cmp> args = {}) {
    if (rc_ == 0) {
      rc_ = seccomp_rule_add_array(ctx_, action, syscall, static_cast<unsigned>(args.size()),
                                   args.begin());
    }
  }

  // A syscall libseccomp may not know: skipped then.
  void AddByName(uint32_t action, const char* name) {
    const int syscall = seccomp_syscall_resolve_name(name);
    if (syscall != __NR_SCMP_ERROR) Add(action, syscall);
  }

  int rc() const { return rc_; }

 private:
  scmp_filter_ctx ctx_;
  int rc_ = 0;
};

void AddRules(FilterBuilder& filter) {
  const uint32_t deny = SCMP_ACT_ERRNO(EPERM);
  const int always_denied[] = {
      // Network and processes.
      SCMP_SYS(socket), SCMP_SYS(socketpair), SCMP_SYS(connect), SCMP_SYS(bind), SCMP_SYS(listen),
      SCMP_SYS(accept), SCMP_SYS(accept4), SCMP_SYS(execve), SCMP_SYS(execveat), SCMP_SYS(fork),
      SCMP_SYS(vfork),
      // Other processes.
      SCMP_SYS(ptrace), SCMP_SYS(process_vm_readv), SCMP_SYS(process_vm_writev),
      SCMP_SYS(process_madvise), SCMP_SYS(pidfd_open), SCMP_SYS(pidfd_getfd),
      SCMP_SYS(pidfd_send_signal), SCMP_SYS(tkill), SCMP_SYS(kcmp), SCMP_SYS(perf_event_open),
      SCMP_SYS(bpf), SCMP_SYS(userfaultfd),
      // Namespaces and mounts.
      SCMP_SYS(unshare), SCMP_SYS(setns), SCMP_SYS(mount), SCMP_SYS(umount2), SCMP_SYS(pivot_root),
      SCMP_SYS(fsopen), SCMP_SYS(fsconfig), SCMP_SYS(fsmount), SCMP_SYS(fspick),
      SCMP_SYS(move_mount), SCMP_SYS(open_tree), SCMP_SYS(mount_setattr),
      // io_uring.
      SCMP_SYS(io_uring_setup), SCMP_SYS(io_uring_enter), SCMP_SYS(io_uring_register),
      // Writing files.
      SCMP_SYS(creat), SCMP_SYS(unlink), SCMP_SYS(unlinkat), SCMP_SYS(rename), SCMP_SYS(renameat),
      SCMP_SYS(renameat2), SCMP_SYS(mkdir), SCMP_SYS(mkdirat), SCMP_SYS(rmdir), SCMP_SYS(mknod),
      SCMP_SYS(mknodat), SCMP_SYS(truncate), SCMP_SYS(ftruncate), SCMP_SYS(chmod), SCMP_SYS(fchmod),
      SCMP_SYS(fchmodat), SCMP_SYS(chown), SCMP_SYS(fchown), SCMP_SYS(lchown), SCMP_SYS(fchownat),
      SCMP_SYS(link), SCMP_SYS(linkat), SCMP_SYS(symlink), SCMP_SYS(symlinkat), SCMP_SYS(utime),
      SCMP_SYS(utimes), SCMP_SYS(futimesat), SCMP_SYS(utimensat), SCMP_SYS(setxattr),
      SCMP_SYS(lsetxattr), SCMP_SYS(fsetxattr), SCMP_SYS(removexattr), SCMP_SYS(lremovexattr),
      SCMP_SYS(fremovexattr)};
  for (int syscall : always_denied) filter.Add(deny, syscall);
  for (const char* name : {"setxattrat", "removexattrat", "file_setattr"}) {
    filter.AddByName(deny, name);
  }
  const int fchmodat2 = seccomp_syscall_resolve_name("fchmodat2");
  if (fchmodat2 != __NR_SCMP_ERROR) {
    filter.Add(deny, fchmodat2);
  } else if (kFchmodat2Number > 0) {
    filter.Add(deny, kFchmodat2Number);
  }

  filter.Add(SCMP_ACT_ERRNO(ENOSYS), SCMP_SYS(clone3));
  filter.Add(SCMP_ACT_ERRNO(ENOSYS), SCMP_SYS(openat2));
  filter.Add(deny, SCMP_SYS(clone), {SCMP_A0(SCMP_CMP_MASKED_EQ, CLONE_THREAD, 0)});

  const scmp_datum_t self = static_cast<scmp_datum_t>(getpid());
  for (const int syscall :
       {SCMP_SYS(kill), SCMP_SYS(tgkill), SCMP_SYS(rt_sigqueueinfo), SCMP_SYS(rt_tgsigqueueinfo)}) {
    filter.Add(deny, syscall, {SCMP_A0(SCMP_CMP_NE, self)});
  }
  filter.Add(deny, SCMP_SYS(prlimit64), {SCMP_A0(SCMP_CMP_NE, 0)});

  for (const uint64_t flag :
       {uint64_t{O_WRONLY}, uint64_t{O_RDWR}, uint64_t{O_CREAT}, uint64_t{O_TRUNC}}) {
    filter.Add(deny, SCMP_SYS(open), {SCMP_A1(SCMP_CMP_MASKED_EQ, flag, flag)});
    filter.Add(deny, SCMP_SYS(openat), {SCMP_A2(SCMP_CMP_MASKED_EQ, flag, flag)});
  }
}

}  // namespace

absl::Status ApplyWorkerLimits(int64_t address_space_bytes, double cpu_seconds) {
  if (address_space_bytes <= 0 || !(cpu_seconds > 0)) {
    return absl::InvalidArgumentError(absl::StrCat(
        "sandbox: limits must be positive (", address_space_bytes, " bytes, ", cpu_seconds, " s)"));
  }
  const rlim_t as = static_cast<rlim_t>(address_space_bytes);
  if (absl::Status s = SetLimit(RLIMIT_AS, as, as, "RLIMIT_AS"); !s.ok()) return s;
  rlimit cpu_limit{};
  if (getrlimit(RLIMIT_CPU, &cpu_limit) != 0) return Errno("getrlimit(RLIMIT_CPU)");
  const rlim_t cpu = std::min(static_cast<rlim_t>(std::ceil(cpu_seconds)), cpu_limit.rlim_max);
  if (absl::Status s = SetLimit(RLIMIT_CPU, cpu, cpu_limit.rlim_max, "RLIMIT_CPU"); !s.ok()) {
    return s;
  }
  return SetLimit(RLIMIT_CORE, 0, 0, "RLIMIT_CORE");
}

absl::Status ApplyFileLimit() {
  DIR* dir = opendir("/proc/self/fd");
  if (dir == nullptr) return Errno("/proc/self/fd");
  rlim_t open_fds = 0;
  while (const dirent* entry = readdir(dir)) {
    if (entry->d_name[0] != '.') ++open_fds;
  }
  closedir(dir);
  return SetLimit(RLIMIT_NOFILE, open_fds + 64, open_fds + 64, "RLIMIT_NOFILE");
}

absl::Status InstallSeccompFilter() {
  if (prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) != 0) return Errno("PR_SET_NO_NEW_PRIVS");
  scmp_filter_ctx ctx = seccomp_init(SCMP_ACT_ALLOW);
  if (ctx == nullptr) return absl::InternalError("sandbox: seccomp_init failed");
  int rc = seccomp_attr_set(ctx, SCMP_FLTATR_CTL_TSYNC, 1);
  if (rc == 0) rc = seccomp_attr_set(ctx, SCMP_FLTATR_ACT_BADARCH, SCMP_ACT_KILL_PROCESS);
  FilterBuilder filter(ctx);
  if (rc == 0) {
    AddRules(filter);
    rc = filter.rc();
  }
  if (rc == 0) rc = seccomp_load(ctx);
  seccomp_release(ctx);
  if (rc != 0) {
    return absl::InternalError(absl::StrCat("sandbox: seccomp filter: ", std::strerror(-rc)));
  }
  return absl::OkStatus();
}

}  // namespace trajbench::plugin_host
