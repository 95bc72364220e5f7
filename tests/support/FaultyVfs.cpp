#include "FaultyVfs.h"

#include <sqlite3.h>

#include <cstring>

namespace oe::test {
namespace {

FaultyVfs* gFaults = nullptr;
sqlite3_vfs* gReal = nullptr;
sqlite3_vfs gVfs;

// Our file wraps the real VFS's file, which lives right behind it in the same allocation.
struct File {
  sqlite3_file base;
  sqlite3_file* real;
};
sqlite3_file* real(sqlite3_file* f) {
  return reinterpret_cast<File*>(f)->real;
}

int xClose(sqlite3_file* f) {
  return real(f)->pMethods->xClose(real(f));
}
int xRead(sqlite3_file* f, void* out, int n, sqlite3_int64 at) {
  return real(f)->pMethods->xRead(real(f), out, n, at);
}
int xWrite(sqlite3_file* f, const void* in, int n, sqlite3_int64 at) {
  if (gFaults->refuse(FaultyVfs::Op::Write)) return SQLITE_IOERR_WRITE;
  return real(f)->pMethods->xWrite(real(f), in, n, at);
}
int xTruncate(sqlite3_file* f, sqlite3_int64 size) {
  if (gFaults->stopped()) return SQLITE_IOERR_TRUNCATE;
  return real(f)->pMethods->xTruncate(real(f), size);
}
int xSync(sqlite3_file* f, int flags) {
  if (gFaults->refuse(FaultyVfs::Op::Sync)) return SQLITE_IOERR_FSYNC;
  return real(f)->pMethods->xSync(real(f), flags);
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
  return real(f)->pMethods->xDeviceCharacteristics(real(f));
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
  File* file = reinterpret_cast<File*>(f);
  file->real = reinterpret_cast<sqlite3_file*>(file + 1);
  int rc = gReal->xOpen(gReal, name, file->real, flags, outFlags);
  file->base.pMethods = file->real->pMethods ? &kMethods : nullptr;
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

bool FaultyVfs::refuse(Op op) {
  if (stopped_) return true;
  int count = op == Op::Write ? ++writes_ : ++syncs_;
  if (!armed_ || op != op_ || count != n_) return false;
  fired_ = true;
  if (fault_ == Fault::Stop) stopped_ = true;
  return true;
}

}  // namespace oe::test
