/* SPDX-License-Identifier: GPL-3.0-or-later */
/* main_mpi.c - sqwell-mpi: the sqwell tool under MPI (`make mpi`).  Every
 * rank runs the same command line; `sweep` then hands its tasks out from
 * rank 0 to the others (cli/sweep.c), every other command runs on each
 * rank as it would alone (use sweep).  Only this file knows MPI: the
 * messages of cli_transport are MPI_Send/MPI_Recv of bytes. */
#include <mpi.h>
#include <stdlib.h>

#include "../cli.h"

static int mpi_send(int dst, int tag, const char *buf, size_t n) {
  if (n > (size_t)0x7fffffff) return -1;
  return MPI_Send(buf, (int)n, MPI_CHAR, dst, tag, MPI_COMM_WORLD) == MPI_SUCCESS ? 0 : -1;
}

static int mpi_recv(int src, int *from, int *tag, char **buf, size_t *n) {
  MPI_Status st;
  int count;
  if (MPI_Probe(src < 0 ? MPI_ANY_SOURCE : src, MPI_ANY_TAG, MPI_COMM_WORLD, &st) != MPI_SUCCESS ||
      MPI_Get_count(&st, MPI_CHAR, &count) != MPI_SUCCESS || count < 0)
    return -1;
  char *b = malloc((size_t)count + 1);
  if (!b) return -1;
  if (MPI_Recv(b, count, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE) !=
      MPI_SUCCESS) {
    free(b);
    return -1;
  }
  b[count] = 0;
  *buf = b, *n = (size_t)count, *from = st.MPI_SOURCE, *tag = st.MPI_TAG;
  return 0;
}

static int mpi_all_ok(int ok) {
  int all = 0;
  if (MPI_Allreduce(&ok, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD) != MPI_SUCCESS) return 0;
  return all == 1;
}

int main(int argc, char **argv) {
  int provided;
  /* tasks run on this thread only: MPI is called from it alone */
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  cli_transport t = {.send = mpi_send, .recv = mpi_recv, .all_ok = mpi_all_ok};
  MPI_Comm_rank(MPI_COMM_WORLD, &t.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &t.size);
  cli_models library = {.create = sqw_model_new, .release = sqw_model_free, .transport = &t};
  int rc = sqwell_main(argc, argv, &library);
  /* one rank's failure is every rank's exit status */
  int worst = rc;
  MPI_Allreduce(&rc, &worst, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return worst;
}
