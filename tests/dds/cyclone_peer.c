/* A second DDS vendor for the dds tests: Eclipse Cyclone DDS (C API) with the type support
 * idlc generates from the plugin's own idl/ros2_msgs.idl. UDP on 127.0.0.1 only, no
 * multicast, unicast discovery (Peers 127.0.0.1). One mode per use:
 *
 *   cyclone_peer echo DOMAIN JOINT_TOPIC ARRAY_TOPIC SECONDS
 *     Subscribes to sensor_msgs/JointState on JOINT_TOPIC, prints each sample it takes as
 *       joint_state stamp=SEC.NANOSEC names=A,B position=P0,P1
 *     and, once it has one, publishes std_msgs/Float64MultiArray on ARRAY_TOPIC every
 *     10 ms: data = [position[0] of the newest JointState, position[1], 42 + samples
 *     taken]. Exits 0 once it has sent 100 answers (or after SECONDS with at least one
 *     JointState taken), 1 without any.
 *
 *   cyclone_peer take DOMAIN JOINT_TOPIC COUNT SECONDS volatile|transient_local
 *     A reliable keep-all JointState reader of the given durability; prints "ready" once
 *     it exists, then one joint_state line (as above) per sample. Exits 0 once it has
 *     taken COUNT, 1 after SECONDS with fewer.
 *
 *   cyclone_peer discover DOMAIN JOINT_TOPIC ARRAY_TOPIC SECONDS
 *     A JointState reader and a Float64MultiArray writer (reliable, volatile, keep-last
 *     10, as ROS 2's default profile); prints the CLOCK_MONOTONIC times (s) of
 *       created=T        the participant and both endpoints exist
 *       reader_matched=T its reader matched a writer
 *       writer_matched=T its writer matched a reader
 *     and exits 0 half a second after both matched (so that the other side sees the
 *     matches too), 1 after SECONDS. For measuring discovery.
 *
 *   cyclone_peer graph DOMAIN NAMESPACE NAME READERS WRITERS SECONDS
 *     What ROS 2 tools see of the other participants: the DCPSParticipant, DCPSPublication
 *     and DCPSSubscription builtin topics, and ros_discovery_info, whose samples it takes
 *     as raw CDR and decodes by hand from rmw_dds_common's .msg definitions (Gid: 16
 *     bytes; NodeEntitiesInfo: namespace, name, reader GIDs, writer GIDs). Prints, once
 *     each, GUIDs as 32 hex digits:
 *       participant GUID user_data=TEXT
 *       writer GUID participant=GUID topic=NAME     (reader likewise)
 *       info gid=GUID node=NAMESPACE NAME readers=GUID,... writers=GUID,...
 *     Exits 0 once a ros_discovery_info sample lists node NAMESPACE/NAME with READERS
 *     readers and WRITERS writers and every GID of the sample (its participant's, those
 *     of all its nodes) has been seen on the builtin topics; 1 after SECONDS.
 *
 * Every mode exits 2 on a usage or DDS error. PEER_TRACE=FILE writes Cyclone's discovery
 * trace to FILE. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "dds/dds.h"
#include "dds/ddsi/ddsi_serdata.h"
#include "ros2_msgs.h"

#define CONFIG_XML                                                                        \
  "<General><Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>"          \
  "<AllowMulticast>false</AllowMulticast></General>"                                      \
  "<Discovery><ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>30"       \
  "</MaxAutoParticipantIndex><Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery>"

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static dds_entity_t participant(const char* domain_arg, dds_entity_t* dom) {
  const dds_domainid_t domain = (dds_domainid_t)strtoul(domain_arg, NULL, 10);
  char xml[2048];
  const char* trace = getenv("PEER_TRACE");
  if (trace != NULL && *trace != '\0')
    snprintf(xml, sizeof xml, "%s<Tracing><Category>%s</Category><OutputFile>%s</OutputFile></Tracing>", CONFIG_XML,
             getenv("PEER_TRACE_CATEGORY") ? getenv("PEER_TRACE_CATEGORY") : "discovery", trace);
  else
    snprintf(xml, sizeof xml, "%s", CONFIG_XML);
  *dom = dds_create_domain(domain, xml);
  const dds_entity_t pp = dds_create_participant(domain, NULL, NULL);
  if (*dom < 0 || pp < 0) {
    fprintf(stderr, "cyclone_peer: no participant: %s\n", dds_strretcode(pp < 0 ? pp : *dom));
    exit(2);
  }
  return pp;
}

static void print_joint_state(const sensor_msgs_msg_dds__JointState_* js) {
  printf("joint_state stamp=%d.%09u names=", js->header.stamp.sec, js->header.stamp.nanosec);
  for (uint32_t i = 0; i < js->name._length; ++i) printf("%s%s", i ? "," : "", js->name._buffer[i]);
  printf(" position=");
  for (uint32_t i = 0; i < js->position._length; ++i) printf("%s%.17g", i ? "," : "", js->position._buffer[i]);
  printf("\n");
  fflush(stdout);
}

static int echo(int argc, char** argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: cyclone_peer echo DOMAIN JOINT_TOPIC ARRAY_TOPIC SECONDS\n");
    return 2;
  }
  const double seconds = strtod(argv[5], NULL);
  dds_entity_t dom;
  const dds_entity_t pp = participant(argv[2], &dom);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t jt = dds_create_topic(pp, &sensor_msgs_msg_dds__JointState__desc, argv[3], NULL, NULL);
  const dds_entity_t at = dds_create_topic(pp, &std_msgs_msg_dds__Float64MultiArray__desc, argv[4], NULL, NULL);
  const dds_entity_t rd = dds_create_reader(pp, jt, qos, NULL);
  const dds_entity_t wr = dds_create_writer(pp, at, qos, NULL);
  dds_delete_qos(qos);
  if (jt < 0 || at < 0 || rd < 0 || wr < 0) {
    fprintf(stderr, "cyclone_peer: no topic, reader or writer\n");
    return 2;
  }

  long taken = 0, published = 0;
  double last[2] = {0, 0};
  double out_data[3];
  const double end = now_s() + seconds;
  double next_pub = 0;
  while (now_s() < end) {
    void* samples[1] = {NULL};
    dds_sample_info_t info[1];
    int n;
    while ((n = dds_take(rd, samples, info, 1, 1)) > 0) {
      const sensor_msgs_msg_dds__JointState_* js = samples[0];
      if (info[0].valid_data && js->position._length >= 2) {
        ++taken;
        last[0] = js->position._buffer[0];
        last[1] = js->position._buffer[1];
        print_joint_state(js);
      }
      dds_return_loan(rd, samples, n);
      samples[0] = NULL;
    }
    if (published >= 100) break; /* a second of answers is enough */
    if (taken > 0 && now_s() >= next_pub) {
      std_msgs_msg_dds__Float64MultiArray_ msg;
      memset(&msg, 0, sizeof msg);
      out_data[0] = last[0];
      out_data[1] = last[1];
      out_data[2] = 42.0 + (double)taken;
      msg.data._length = msg.data._maximum = 3;
      msg.data._buffer = out_data;
      msg.data._release = false;
      if (dds_write(wr, &msg) == DDS_RETCODE_OK) ++published;
      next_pub = now_s() + 0.010;
    }
    dds_sleepfor(DDS_MSECS(1));
  }
  dds_delete(pp);
  dds_delete(dom);
  return taken > 0 ? 0 : 1;
}

static int take(int argc, char** argv) {
  if (argc != 7 || (strcmp(argv[6], "volatile") != 0 && strcmp(argv[6], "transient_local") != 0)) {
    fprintf(stderr, "usage: cyclone_peer take DOMAIN JOINT_TOPIC COUNT SECONDS volatile|transient_local\n");
    return 2;
  }
  const long count = strtol(argv[4], NULL, 10);
  const double seconds = strtod(argv[5], NULL);
  dds_entity_t dom;
  const dds_entity_t pp = participant(argv[2], &dom);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  dds_qset_durability(qos, strcmp(argv[6], "volatile") == 0 ? DDS_DURABILITY_VOLATILE : DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t jt = dds_create_topic(pp, &sensor_msgs_msg_dds__JointState__desc, argv[3], NULL, NULL);
  const dds_entity_t rd = dds_create_reader(pp, jt, qos, NULL);
  dds_delete_qos(qos);
  if (jt < 0 || rd < 0) {
    fprintf(stderr, "cyclone_peer: no topic or reader\n");
    return 2;
  }
  printf("ready\n");
  fflush(stdout);
  long taken = 0;
  const double end = now_s() + seconds;
  while (taken < count && now_s() < end) {
    void* samples[1] = {NULL};
    dds_sample_info_t info[1];
    int n;
    while ((n = dds_take(rd, samples, info, 1, 1)) > 0) {
      if (info[0].valid_data) {
        ++taken;
        print_joint_state(samples[0]);
      }
      dds_return_loan(rd, samples, n);
      samples[0] = NULL;
    }
    dds_sleepfor(DDS_MSECS(1));
  }
  dds_delete(pp);
  dds_delete(dom);
  return taken >= count ? 0 : 1;
}

static int discover(int argc, char** argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: cyclone_peer discover DOMAIN JOINT_TOPIC ARRAY_TOPIC SECONDS\n");
    return 2;
  }
  const double seconds = strtod(argv[5], NULL);
  dds_entity_t dom;
  const dds_entity_t pp = participant(argv[2], &dom);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 10);
  const dds_entity_t jt = dds_create_topic(pp, &sensor_msgs_msg_dds__JointState__desc, argv[3], NULL, NULL);
  const dds_entity_t at = dds_create_topic(pp, &std_msgs_msg_dds__Float64MultiArray__desc, argv[4], NULL, NULL);
  const dds_entity_t rd = dds_create_reader(pp, jt, qos, NULL);
  const dds_entity_t wr = dds_create_writer(pp, at, qos, NULL);
  dds_delete_qos(qos);
  if (jt < 0 || at < 0 || rd < 0 || wr < 0) {
    fprintf(stderr, "cyclone_peer: no topic, reader or writer\n");
    return 2;
  }
  printf("created=%.6f\n", now_s());
  fflush(stdout);
  int reader_matched = 0, writer_matched = 0;
  const double end = now_s() + seconds;
  while (!(reader_matched && writer_matched) && now_s() < end) {
    dds_subscription_matched_status_t rs;
    dds_publication_matched_status_t ws;
    if (!reader_matched && dds_get_subscription_matched_status(rd, &rs) == DDS_RETCODE_OK && rs.current_count > 0) {
      reader_matched = 1;
      printf("reader_matched=%.6f\n", now_s());
      fflush(stdout);
    }
    if (!writer_matched && dds_get_publication_matched_status(wr, &ws) == DDS_RETCODE_OK && ws.current_count > 0) {
      writer_matched = 1;
      printf("writer_matched=%.6f\n", now_s());
      fflush(stdout);
    }
    dds_sleepfor(DDS_USECS(200));
  }
  if (reader_matched && writer_matched) dds_sleepfor(DDS_MSECS(500));
  dds_delete(pp);
  dds_delete(dom);
  return reader_matched && writer_matched ? 0 : 1;
}

/* ---- graph: the ROS 2 view of the other participants ---- */

#define MAX_SEEN 256
typedef struct {
  uint8_t guid[16], participant[16];
  char topic[256];
} seen_endpoint;
static seen_endpoint seen_writers[MAX_SEEN], seen_readers[MAX_SEEN];
static int n_seen_writers, n_seen_readers;
static uint8_t seen_participants[MAX_SEEN][16];
static int n_seen_participants;

static void hex(const uint8_t* g, char out[33]) {
  for (int i = 0; i < 16; ++i) sprintf(out + 2 * i, "%02x", g[i]);
}

/* CDR as it came off the wire: a 4-byte encapsulation header (byte 1 odd: little
 * endian), then the body, whose alignment counts from its own start. */
typedef struct {
  const uint8_t* b;
  size_t n, pos;
  int le, ok;
} cdr;
static uint32_t cdr_u32(cdr* c) {
  c->pos = (c->pos + 3) & ~(size_t)3;
  if (c->pos + 4 > c->n) {
    c->ok = 0;
    return 0;
  }
  const uint8_t* p = c->b + c->pos;
  c->pos += 4;
  return c->le ? (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24
               : (uint32_t)p[3] | (uint32_t)p[2] << 8 | (uint32_t)p[1] << 16 | (uint32_t)p[0] << 24;
}
static void cdr_bytes(cdr* c, uint8_t* out, size_t k) {
  if (c->pos + k > c->n) {
    c->ok = 0;
    return;
  }
  memcpy(out, c->b + c->pos, k);
  c->pos += k;
}
static void cdr_string(cdr* c, char* out, size_t max) { /* length with its NUL, then the bytes */
  const uint32_t len = cdr_u32(c);
  if (!c->ok || len == 0 || len > max || c->pos + len > c->n) {
    c->ok = 0;
    return;
  }
  memcpy(out, c->b + c->pos, len);
  out[len - 1] = '\0';
  c->pos += len;
}

static int seen_participant(const uint8_t* g) {
  for (int i = 0; i < n_seen_participants; ++i)
    if (memcmp(seen_participants[i], g, 16) == 0) return 1;
  return 0;
}
static int seen_endpoint_in(const seen_endpoint* v, int n, const uint8_t* g) {
  for (int i = 0; i < n; ++i)
    if (memcmp(v[i].guid, g, 16) == 0) return 1;
  return 0;
}

/* Prints the sample's nodes (when `print`); 1 when it lists the wanted node with its
 * counts of endpoints, and every GID it holds has been seen on the builtin topics. */
static int decode_info(const uint8_t* buf, size_t n, int print, const char* want_ns, const char* want_name,
                       uint32_t want_readers, uint32_t want_writers) {
  if (n < 4) return 0;
  cdr c = {buf + 4, n - 4, 0, buf[1] & 1, 1};
  uint8_t gid[16];
  char g[33];
  cdr_bytes(&c, gid, 16);
  hex(gid, g);
  const uint32_t nodes = cdr_u32(&c);
  int wanted = 0, all_seen = seen_participant(gid);
  for (uint32_t k = 0; c.ok && k < nodes; ++k) {
    char ns[257], name[257], line[16384];
    cdr_string(&c, ns, sizeof ns);
    cdr_string(&c, name, sizeof name);
    int at = snprintf(line, sizeof line, "info gid=%s node=%s %s readers=", g, ns, name);
    uint32_t counts[2];
    for (int kind = 0; kind < 2 && c.ok; ++kind) { /* readers, then writers */
      if (kind == 1) at += snprintf(line + at, sizeof line - (size_t)at, " writers=");
      counts[kind] = cdr_u32(&c);
      for (uint32_t i = 0; i < counts[kind] && c.ok && at < (int)sizeof line - 40; ++i) {
        uint8_t e[16];
        char eh[33];
        cdr_bytes(&c, e, 16);
        hex(e, eh);
        at += snprintf(line + at, sizeof line - (size_t)at, "%s%s", i ? "," : "", eh);
        all_seen &= kind == 0 ? seen_endpoint_in(seen_readers, n_seen_readers, e)
                              : seen_endpoint_in(seen_writers, n_seen_writers, e);
      }
    }
    if (!c.ok) break;
    if (print) printf("%s\n", line);
    if (strcmp(ns, want_ns) == 0 && strcmp(name, want_name) == 0 && counts[0] == want_readers &&
        counts[1] == want_writers)
      wanted = 1;
  }
  if (!c.ok && print) printf("info: a sample of %zu bytes that is not a ParticipantEntitiesInfo\n", n);
  fflush(stdout);
  return c.ok && wanted && all_seen;
}

static void take_endpoints(dds_entity_t rd, seen_endpoint* v, int* n, const char* what, const uint8_t* self) {
  void* samples[1] = {NULL};
  dds_sample_info_t info[1];
  while (dds_take(rd, samples, info, 1, 1) > 0) {
    const dds_builtintopic_endpoint_t* e = samples[0];
    if (info[0].valid_data && memcmp(e->participant_key.v, self, 16) != 0 && !seen_endpoint_in(v, *n, e->key.v) &&
        *n < MAX_SEEN) {
      memcpy(v[*n].guid, e->key.v, 16);
      memcpy(v[*n].participant, e->participant_key.v, 16);
      snprintf(v[*n].topic, sizeof v[*n].topic, "%s", e->topic_name);
      ++*n;
      char g[33], p[33];
      hex(e->key.v, g);
      hex(e->participant_key.v, p);
      printf("%s %s participant=%s topic=%s\n", what, g, p, e->topic_name);
      fflush(stdout);
    }
    dds_return_loan(rd, samples, 1);
    samples[0] = NULL;
  }
}

static int graph(int argc, char** argv) {
  if (argc != 8) {
    fprintf(stderr, "usage: cyclone_peer graph DOMAIN NAMESPACE NAME READERS WRITERS SECONDS\n");
    return 2;
  }
  const uint32_t want_readers = (uint32_t)strtoul(argv[5], NULL, 10),
                 want_writers = (uint32_t)strtoul(argv[6], NULL, 10);
  const double seconds = strtod(argv[7], NULL);
  dds_entity_t dom;
  const dds_entity_t pp = participant(argv[2], &dom);
  dds_guid_t self;
  if (dds_get_guid(pp, &self) != DDS_RETCODE_OK) return 2;
  /* As rmw reads it: reliable, transient-local, keep-last 1. */
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t it =
      dds_create_topic(pp, &rmw_dds_common_msg_dds__ParticipantEntitiesInfo__desc, "ros_discovery_info", NULL, NULL);
  const dds_entity_t info_rd = dds_create_reader(pp, it, qos, NULL);
  dds_delete_qos(qos);
  const dds_entity_t prd = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, NULL, NULL);
  const dds_entity_t wrd = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, NULL, NULL);
  const dds_entity_t rrd = dds_create_reader(pp, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, NULL, NULL);
  if (it < 0 || info_rd < 0 || prd < 0 || wrd < 0 || rrd < 0) {
    fprintf(stderr, "cyclone_peer: no topic or reader\n");
    return 2;
  }
  int complete = 0;
  const double end = now_s() + seconds;
  /* the latest ros_discovery_info sample, checked again as the builtin topics fill in */
  uint8_t* last = NULL;
  size_t last_n = 0;
  while (!complete && now_s() < end) {
    void* samples[1] = {NULL};
    dds_sample_info_t info[1];
    while (dds_take(prd, samples, info, 1, 1) > 0) {
      const dds_builtintopic_participant_t* p = samples[0];
      if (info[0].valid_data && memcmp(p->key.v, self.v, 16) != 0 && !seen_participant(p->key.v) &&
          n_seen_participants < MAX_SEEN) {
        memcpy(seen_participants[n_seen_participants++], p->key.v, 16);
        void* ud = NULL;
        size_t sz = 0;
        char g[33];
        hex(p->key.v, g);
        const int has = dds_qget_userdata(p->qos, &ud, &sz);
        printf("participant %s user_data=%.*s\n", g, has ? (int)sz : 0, has && ud ? (const char*)ud : "");
        fflush(stdout);
        dds_free(ud);
      }
      dds_return_loan(prd, samples, 1);
      samples[0] = NULL;
    }
    take_endpoints(wrd, seen_writers, &n_seen_writers, "writer", self.v);
    take_endpoints(rrd, seen_readers, &n_seen_readers, "reader", self.v);
    struct ddsi_serdata* sd[1] = {NULL};
    int fresh = 0;
    while (dds_takecdr(info_rd, sd, 1, info, DDS_ANY_STATE) > 0) {
      if (info[0].valid_data) {
        free(last);
        last_n = ddsi_serdata_size(sd[0]);
        last = malloc(last_n);
        ddsi_serdata_to_ser(sd[0], 0, last_n, last);
        fresh = 1;
      }
      ddsi_serdata_unref(sd[0]);
      sd[0] = NULL;
    }
    static size_t checked_with = (size_t)-1;
    const size_t now_known = (size_t)(n_seen_participants + n_seen_writers + n_seen_readers);
    if (last != NULL && (fresh || checked_with != now_known)) {
      checked_with = now_known;
      complete = decode_info(last, last_n, fresh, argv[3], argv[4], want_readers, want_writers);
    }
    dds_sleepfor(DDS_MSECS(2));
  }
  free(last);
  dds_delete(pp);
  dds_delete(dom);
  return complete ? 0 : 1;
}

int main(int argc, char** argv) {
  if (argc >= 2 && strcmp(argv[1], "echo") == 0) return echo(argc, argv);
  if (argc >= 2 && strcmp(argv[1], "take") == 0) return take(argc, argv);
  if (argc >= 2 && strcmp(argv[1], "discover") == 0) return discover(argc, argv);
  if (argc >= 2 && strcmp(argv[1], "graph") == 0) return graph(argc, argv);
  fprintf(stderr, "usage: cyclone_peer echo|take|discover|graph DOMAIN ...\n");
  return 2;
}
