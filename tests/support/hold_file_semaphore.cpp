// Test helper: leaves the named semaphore that Open MPI's "sm" shared-file-pointer
// component keys on a file name (/dev/shm/sem.OMPIO_<name>) taken, as a run killed
// inside MPI_File_open does, or removes it again.
// Usage: hold_file_semaphore take|release NAME
#include <fcntl.h>
#include <semaphore.h>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: hold_file_semaphore take|release NAME\n");
    return 2;
  }
  const std::string action = argv[1];
  const std::string name = "/OMPIO_" + std::string(argv[2]);
  if (action == "release") return sem_unlink(name.c_str()) == 0 ? 0 : 1;
  if (action != "take") return 2;
  // Count 0: the next sem_wait on it blocks, as after a killed holder.
  sem_t* sem = sem_open(name.c_str(), O_CREAT, 0644, 0U);
  if (sem == SEM_FAILED) {
    std::perror("sem_open");
    return 1;
  }
  while (sem_trywait(sem) == 0) {
  }
  sem_close(sem);
  return 0;
}
