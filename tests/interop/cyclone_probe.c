// A participant of another vendor's DDS (Eclipse Cyclone DDS, Debian's 0.10) on the floor's domain, its types built
// from the project's IDL by Cyclone's own idlc (issue 25). One mode per run, its findings printed as "key value"
// lines for the interop test to read:
//   topics SECONDS              every publication and subscription Cyclone discovered: "endpoint W|R TOPIC TYPE"
//   pose SECONDS                reads mf/pose: "pose samples N rate_hz R valid V z_min_mm A z_max_mm B z_mean_mm C"
//   ping SERVICE SECONDS        writes a CMD_PING on mf/command as our tools do (reliable, volatile) and waits for
//                               the replies on mf/command/reply: "reply RESPONDER accepted|refused MESSAGE"
//   coil-targets-exclusive SECONDS
//                               a writer on mf/coil_targets with EXCLUSIVE ownership, where the amplifiers' readers
//                               ask for SHARED: a QoS that must not match. It writes nothing.
// Its first line is "participant GUID-PREFIX". Exit status 0 when the mode ran, 1 on a DDS failure (the reason on stderr), 2 on a bad command line.
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include <dds/dds.h>

#include "command.h"
#include "coils.h"
#include "pose.h"

static int64_t now_ns(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

static int fail(const char *what, dds_return_t rc) {
  fprintf(stderr, "cyclone_probe: %s: %s\n", what, dds_strretcode(rc));
  return 1;
}

// Takes every sample the reader holds; calls `each` on the valid ones.
typedef void (*sample_fn)(const void *sample, void *state);
static int take_all(dds_entity_t reader, sample_fn each, void *state) {
  enum { kBatch = 64 };
  void *samples[kBatch] = {NULL};
  dds_sample_info_t infos[kBatch];
  const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
  if (n < 0) return (int)n;
  for (int i = 0; i < n; ++i)
    if (infos[i].valid_data) each(samples[i], state);
  dds_return_loan(reader, samples, n);
  return (int)n;
}

// Waits on the reader's data for at most `seconds`, taking as it comes.
static int drain_for(dds_entity_t participant, dds_entity_t reader, double seconds, sample_fn each, void *state) {
  const dds_entity_t waitset = dds_create_waitset(participant);
  const dds_entity_t condition = dds_create_readcondition(reader, DDS_ANY_STATE);
  dds_waitset_attach(waitset, condition, reader);
  const int64_t until = now_ns() + (int64_t)(seconds * 1e9);
  while (now_ns() < until) {
    dds_waitset_wait(waitset, NULL, 0, DDS_MSECS(50));
    if (take_all(reader, each, state) < 0) return 1;
  }
  dds_delete(condition);
  dds_delete(waitset);
  return 0;
}

static void print_endpoint(const void *sample, void *kind) {
  const dds_builtintopic_endpoint_t *e = sample;
  printf("endpoint %s %s %s\n", (const char *)kind, e->topic_name, e->type_name);
}

static int run_topics(dds_entity_t participant, double seconds) {
  const dds_entity_t writers = dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, NULL, NULL);
  const dds_entity_t readers = dds_create_reader(participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, NULL, NULL);
  if (writers < 0 || readers < 0) return fail("builtin topic readers", writers < 0 ? writers : readers);
  const int64_t until = now_ns() + (int64_t)(seconds * 1e9);
  while (now_ns() < until) {
    dds_sleepfor(DDS_MSECS(100));
    take_all(writers, print_endpoint, "W");
    take_all(readers, print_endpoint, "R");
  }
  return 0;
}

struct PoseStats {
  long samples, valid;
  double z_min_m, z_max_m, z_sum_m;
  int64_t first_ns, last_ns;
};

static void count_pose(const void *sample, void *state) {
  const mf_msg_MoverPose *p = sample;
  struct PoseStats *s = state;
  const int64_t t = now_ns();
  if (s->samples++ == 0) s->first_ns = t;
  s->last_ns = t;
  if (!p->valid) return;
  const double z = p->pose_in_global.z_m;
  if (s->valid++ == 0 || z < s->z_min_m) s->z_min_m = z;
  if (s->valid == 1 || z > s->z_max_m) s->z_max_m = z;
  s->z_sum_m += z;
}

static int run_pose(dds_entity_t participant, double seconds) {
  const dds_entity_t topic = dds_create_topic(participant, &mf_msg_MoverPose_desc, "mf/pose", NULL, NULL);
  if (topic < 0) return fail("topic mf/pose", topic);
  // The floor's pose readers' QoS (deploy/qos/magfloor_qos.xml, mf.pose.reader): best effort, volatile, latest.
  dds_qos_t *qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader < 0) return fail("reader on mf/pose", reader);
  struct PoseStats s = {0};
  if (drain_for(participant, reader, seconds, count_pose, &s)) return fail("take on mf/pose", DDS_RETCODE_ERROR);
  const double span_s = (double)(s.last_ns - s.first_ns) * 1e-9;
  printf("pose samples %ld rate_hz %.1f valid %ld z_min_mm %.4f z_max_mm %.4f z_mean_mm %.4f\n", s.samples,
         span_s > 0 ? (double)(s.samples - 1) / span_s : 0.0, s.valid, s.z_min_m * 1e3, s.z_max_m * 1e3,
         s.valid ? s.z_sum_m / (double)s.valid * 1e3 : 0.0);
  return 0;
}

// The floor's command QoS (mf.command.writer, mf.command.reply.reader): reliable, volatile, the last 32.
static dds_qos_t *command_qos(void) {
  dds_qos_t *qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(50));
  dds_qset_durability(qos, DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 32);
  return qos;
}

struct Replies {
  uint64_t request_id;
  int count;
};

static void print_reply(const void *sample, void *state) {
  const mf_msg_CommandReply *r = sample;
  struct Replies *replies = state;
  if (r->request_id != replies->request_id) return;
  ++replies->count;
  printf("reply %s %s %s\n", r->responder, r->accepted ? "accepted" : "refused", r->message);
  fflush(stdout);
}

static int run_ping(dds_entity_t participant, const char *service, double seconds) {
  const dds_entity_t command_topic = dds_create_topic(participant, &mf_msg_Command_desc, "mf/command", NULL, NULL);
  const dds_entity_t reply_topic =
      dds_create_topic(participant, &mf_msg_CommandReply_desc, "mf/command/reply", NULL, NULL);
  if (command_topic < 0 || reply_topic < 0) return fail("command topics", command_topic < 0 ? command_topic : reply_topic);
  dds_qos_t *qos = command_qos();
  const dds_entity_t writer = dds_create_writer(participant, command_topic, qos, NULL);
  const dds_entity_t reader = dds_create_reader(participant, reply_topic, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0 || reader < 0) return fail("command writer or reply reader", writer < 0 ? writer : reader);
  // A reliable volatile command reaches only the readers matched when it is written: wait for the floor's.
  const int64_t until = now_ns() + (int64_t)(seconds * 1e9);
  dds_publication_matched_status_t matched = {0};
  while (now_ns() < until && (dds_get_publication_matched_status(writer, &matched), matched.current_count == 0))
    dds_sleepfor(DDS_MSECS(20));
  printf("command readers matched %u\n", matched.current_count);
  dds_sleepfor(DDS_MSECS(300));  // the reply writers matched to our reader too (discovery runs both ways)
  mf_msg_Command command;
  memset(&command, 0, sizeof command);
  command.request_id = ((uint64_t)now_ns() << 8) | 0x25;
  snprintf(command.sender, sizeof command.sender, "cyclone-probe/%d", (int)getpid());
  snprintf(command.target_service, sizeof command.target_service, "%s", service);
  command.mover_id = -1;
  command.section_id = -1;
  command.kind = mf_msg_CMD_PING;
  const dds_return_t rc = dds_write(writer, &command);
  if (rc != DDS_RETCODE_OK) return fail("write on mf/command", rc);
  struct Replies replies = {command.request_id, 0};
  // Every instance of the service answers within a second of the first reply (or the time left runs out).
  while (now_ns() < until && replies.count == 0)
    if (drain_for(participant, reader, 0.1, print_reply, &replies)) return fail("take on mf/command/reply", DDS_RETCODE_ERROR);
  if (drain_for(participant, reader, 1.0, print_reply, &replies)) return fail("take on mf/command/reply", DDS_RETCODE_ERROR);
  printf("replies %d\n", replies.count);
  return 0;
}

static int run_exclusive_coil_targets(dds_entity_t participant, double seconds) {
  const dds_entity_t topic = dds_create_topic(participant, &mf_msg_CoilTargets_desc, "mf/coil_targets", NULL, NULL);
  if (topic < 0) return fail("topic mf/coil_targets", topic);
  dds_qos_t *qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_ownership(qos, DDS_OWNERSHIP_EXCLUSIVE);
  const dds_entity_t writer = dds_create_writer(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (writer < 0) return fail("writer on mf/coil_targets", writer);
  const int64_t until = now_ns() + (int64_t)(seconds * 1e9);
  dds_offered_incompatible_qos_status_t incompatible = {0};
  dds_publication_matched_status_t matched = {0};
  while (now_ns() < until) dds_sleepfor(DDS_MSECS(100));
  dds_get_offered_incompatible_qos_status(writer, &incompatible);
  dds_get_publication_matched_status(writer, &matched);
  printf("coil-targets matched %u incompatible %u\n", matched.current_count, incompatible.total_count);
  return 0;
}

int main(int argc, char **argv) {
  if (argc < 3) {
    fprintf(stderr, "usage: cyclone_probe DOMAIN topics|pose|ping SERVICE|coil-targets-exclusive SECONDS\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const char *mode = argv[2];
  const int with_service = strcmp(mode, "ping") == 0;
  if (argc != 4 + with_service) {
    fprintf(stderr, "cyclone_probe: mode %s takes %s\n", mode, with_service ? "SERVICE SECONDS" : "SECONDS");
    return 2;
  }
  const double seconds = atof(argv[3 + with_service]);
  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) return fail("participant", participant);
  // Its GUID prefix as the floor's logs write one (01.10.xx...: Cyclone's vendor id first).
  dds_guid_t guid;
  if (dds_get_guid(participant, &guid) == DDS_RETCODE_OK) {
    printf("participant");
    for (int i = 0; i < 12; ++i) printf("%c%02x", i ? '.' : ' ', guid.v[i]);
    printf("\n");
    fflush(stdout);
  }
  int rc = 2;
  if (strcmp(mode, "topics") == 0) rc = run_topics(participant, seconds);
  else if (strcmp(mode, "pose") == 0) rc = run_pose(participant, seconds);
  else if (with_service) rc = run_ping(participant, argv[3], seconds);
  else if (strcmp(mode, "coil-targets-exclusive") == 0) rc = run_exclusive_coil_targets(participant, seconds);
  else fprintf(stderr, "cyclone_probe: no mode '%s'\n", mode);
  fflush(stdout);
  dds_delete(participant);
  return rc;
}
