#include "FaultyVfs.h"

#include <sqlite3.h>

#include <cstring>
#include <new>
#include <set>
#include <string>
#include <vector>

namespace oe::test {
namespace {

FaultyVfs* gFaults = nullptr;
sqlite3_vfs* gReal = nullptr;
sqlite3_vfs gVfs;

// What a file looked like before each write since its last sync, to undo them on a power loss.
struct Unsynced {
  bool journal = false;
  sqlite3_int64 sizeAtSync = -1;  // -1: not yet known
  struct Undo {
    sqlite3_int64 offset;
    std::vector<char> before;  // the bytes the write replaced (short where it extended the file)
  };
  std::vector<Undo> undos;
};

// Our file: SQLite's header, our bookkeeping, then the real VFS's file in the same allocation.
struct File {
  sqlite3_file base;
  Unsynced* unsynced;
  sqlite3_file* real;
};
std::set<File*> gOpen;

File* file(sqlite3_file* f) {
  return reinterpret_cast<File*>(f);
}
sqlite3_file* real(sqlite3_file* f) {
  return file(f)->real;
}

// The power goes: every journal loses its writes since its last sync.
void losePower() {
  for (File* f : gOpen) {
    Unsynced& u = *f->unsynced;
    if (!u.journal) continue;
    for (size_t i = u.undos.size(); i-- > 0;) {
      const Unsynced::Undo& w = u.undos[i];
      if (!w.before.empty())
        f->real->pMethods->xWrite(f->real, w.before.data(), int(w.before.size()), w.offset);
    }
    if (u.sizeAtSync >= 0) f->real->pMethods->xTruncate(f->real, u.sizeAtSync);
    u.undos.clear();
  }
}

int xClose(sqlite3_file* f) {
  gOpen.erase(file(f));
  delete file(f)->unsynced;
  return real(f)->pMethods->xClose(real(f));
}
int xRead(sqlite3_file* f, void* out, int n, sqlite3_int64 at) {
  return real(f)->pMethods->xRead(real(f), out, n, at);
}
int xWrite(sqlite3_file* f, const void* in, int n, sqlite3_int64 at) {
  bool powerOff = false;
  if (gFaults->refuse(FaultyVfs::Op::Write, &powerOff)) {
    if (powerOff) losePower();
    return SQLITE_IOERR_WRITE;
  }
  Unsynced& u = *file(f)->unsynced;
  sqlite3_int64 size = 0;
  real(f)->pMethods->xFileSize(real(f), &size);
  if (u.sizeAtSync < 0) u.sizeAtSync = size;
  Unsynced::Undo undo{at, {}};
  if (at < size) {
    undo.before.resize(size_t(std::min<sqlite3_int64>(n, size - at)));
    real(f)->pMethods->xRead(real(f), undo.before.data(), int(undo.before.size()), at);
  }
  u.undos.push_back(std::move(undo));
  return real(f)->pMethods->xWrite(real(f), in, n, at);
}
int xTruncate(sqlite3_file* f, sqlite3_int64 size) {
  if (gFaults->stopped()) return SQLITE_IOERR_TRUNCATE;
  return real(f)->pMethods->xTruncate(real(f), size);
}
int xSync(sqlite3_file* f, int flags) {
  bool powerOff = false;
  if (gFaults->refuse(FaultyVfs::Op::Sync, &powerOff)) {
    if (powerOff) losePower();
    return SQLITE_IOERR_FSYNC;
  }
  int rc = real(f)->pMethods->xSync(real(f), flags);
  if (rc == SQLITE_OK) {
    Unsynced& u = *file(f)->unsynced;
    u.undos.clear();
    real(f)->pMethods->xFileSize(real(f), &u.sizeAtSync);
  }
  return rc;
}
int xFileSize(sqlite3_file* f, sqlite3_int64* size) {
  return real(f)->pMethods->xFileSize(real(f), size);
}
int xLock(sqlite3_file* f, int level) {
  return real(f)->pMethods->xLock(real(f), level);
}
int xUnlock(sqlite3_file* f, int level) {
  return real(f)->pMethods->xUnlock(real(f), level);
}
int xCheckReservedLock(sqlite3_file* f, int* out) {
  return real(f)->pMethods->xCheckReservedLock(real(f), out);
}
int xFileControl(sqlite3_file* f, int op, void* arg) {
  return real(f)->pMethods->xFileControl(real(f), op, arg);
}
int xSectorSize(sqlite3_file* f) {
  return real(f)->pMethods->xSectorSize(real(f));
}
int xDeviceCharacteristics(sqlite3_file* f) {
  // Claim nothing (no atomic or safe-append writes): SQLite then syncs as on the weakest disk.
  (void)f;
  return 0;
}

// Version 1: no shared memory or memory mapping, so every change to a file passes xWrite.
const sqlite3_io_methods kMethods = [] {
  sqlite3_io_methods m{};
  m.iVersion = 1;
  m.xClose = xClose;
  m.xRead = xRead;
  m.xWrite = xWrite;
  m.xTruncate = xTruncate;
  m.xSync = xSync;
  m.xFileSize = xFileSize;
  m.xLock = xLock;
  m.xUnlock = xUnlock;
  m.xCheckReservedLock = xCheckReservedLock;
  m.xFileControl = xFileControl;
  m.xSectorSize = xSectorSize;
  m.xDeviceCharacteristics = xDeviceCharacteristics;
  return m;
}();

int xOpen(sqlite3_vfs*, const char* name, sqlite3_file* f, int flags, int* outFlags) {
  File* fl = file(f);
  fl->real = reinterpret_cast<sqlite3_file*>(fl + 1);
  int rc = gReal->xOpen(gReal, name, fl->real, flags, outFlags);
  fl->base.pMethods = nullptr;
  if (rc != SQLITE_OK || !fl->real->pMethods) return rc;
  fl->base.pMethods = &kMethods;
  fl->unsynced = new Unsynced;
  fl->unsynced->journal = (flags & SQLITE_OPEN_MAIN_JOURNAL) != 0;
  gOpen.insert(fl);
  return rc;
}
int xDelete(sqlite3_vfs*, const char* name, int syncDir) {
  if (gFaults->stopped()) return SQLITE_IOERR_DELETE;
  return gReal->xDelete(gReal, name, syncDir);
}

}  // namespace

FaultyVfs& FaultyVfs::install() {
  static FaultyVfs faults;
  if (!gFaults) {
    gFaults = &faults;
    gReal = sqlite3_vfs_find(nullptr);
    gVfs = *gReal;  // everything else passes straight through
    gVfs.zName = "oe-faulty";
    gVfs.szOsFile = int(sizeof(File)) + gReal->szOsFile;
    gVfs.pNext = nullptr;
    gVfs.xOpen = xOpen;
    gVfs.xDelete = xDelete;
    sqlite3_vfs_register(&gVfs, 1);
  }
  faults.reset();
  return faults;
}

void FaultyVfs::reset() {
  writes_ = syncs_ = 0;
  armed_ = fired_ = stopped_ = false;
}

void FaultyVfs::arm(Op op, int n, Fault fault) {
  reset();
  armed_ = true;
  op_ = op;
  n_ = n;
  fault_ = fault;
}

bool FaultyVfs::refuse(Op op, bool* powerOff) {
  *powerOff = false;
  if (stopped_) return true;
  int count = op == Op::Write ? ++writes_ : ++syncs_;
  if (!armed_ || op != op_ || count != n_) return false;
  fired_ = true;
  if (fault_ != Fault::Fail) stopped_ = true;
  *powerOff = fault_ == Fault::PowerLoss;
  return true;
}

}  // namespace oe::test
