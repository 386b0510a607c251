/* A ROS 2 robot made of Cyclone DDS alone (no gpmppi code), standing in for a robot's drivers
 * (docs/ros2.md): it takes the simulator's data off the simulator's own topics, as Gazebo's ROS
 * plugins would, and speaks standard ROS 2 messages to the stack:
 *
 *   rt/sim/points (gpmppi PointCloud) -> rt/velodyne_points (sensor_msgs/PointCloud2, best effort)
 *   rt/sim/odom   (gpmppi Odometry)   -> rt/odom (nav_msgs/Odometry), rt/tf (odom -> base_link)
 *   rt/sim/goal   (gpmppi Goal)       -> rt/goal_pose (geometry_msgs/PoseStamped, as RViz sends it)
 *   rt/cmd_vel (geometry_msgs/Twist)  -> rt/sim/cmd_vel, which drives the simulated base
 *   at start                          -> rt/tf_static (base_link -> velodyne, mount height argv[2])
 *
 * It also reads what a robot's RViz would, rt/gpmppi/costmap_grid (nav_msgs/OccupancyGrid) and
 * rt/gpmppi/path (nav_msgs/Path), and on SIGTERM prints one summary line of what it saw.
 *
 *   cyclone_robot DOMAIN MOUNT_Z
 *
 * The type names are those ROS 2 puts on the wire (sensor_msgs::msg::dds_::PointCloud2_), as
 * rmw_cyclonedds does. */
#include <dds/dds.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/Twist.h"
#include "gpmppi_msgs/msg/Goal.h"
#include "gpmppi_msgs/msg/Odometry.h"
#include "gpmppi_msgs/msg/PointCloud.h"
#include "nav_msgs/msg/OccupancyGrid.h"
#include "nav_msgs/msg/Odometry.h"
#include "nav_msgs/msg/Path.h"
#include "sensor_msgs/msg/PointCloud2.h"
#include "tf2_msgs/msg/TFMessage.h"

static volatile sig_atomic_t stopping = 0;
static void on_signal(int sig) {
  (void)sig;
  stopping = 1;
}

static void check(dds_entity_t e, const char* what) {
  if (e < 0) {
    fprintf(stderr, "cyclone_robot: %s: %s\n", what, dds_strretcode(-e));
    exit(2);
  }
}

/* A topic under the ROS 2 type name (idlc names the type after the IDL module: the descriptor is
 * copied with the other name). */
static dds_entity_t topic(dds_entity_t participant, const dds_topic_descriptor_t* desc,
                          const char* ros_type, const char* name) {
  dds_topic_descriptor_t* renamed = malloc(sizeof *renamed);
  memcpy(renamed, desc, sizeof *renamed);
  *(const char**)&renamed->m_typename = ros_type;
  dds_entity_t t = dds_create_topic(participant, renamed, name, NULL, NULL);
  check(t, name);
  return t;
}

enum { kReliable = 1, kLatched = 2 };

static dds_qos_t* qos_of(int flags, int depth) {
  dds_qos_t* qos = dds_create_qos();
  if (flags & kReliable) {
    dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  } else {
    dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  dds_qset_durability(
      qos, (flags & kLatched) ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, depth);
  return qos;
}

enum { kReader, kWriter };

static dds_entity_t endpoint(int kind, dds_entity_t participant, dds_entity_t t, int flags,
                             int depth) {
  dds_qos_t* qos = qos_of(flags, depth);
  dds_entity_t e = kind == kReader ? dds_create_reader(participant, t, qos, NULL)
                                   : dds_create_writer(participant, t, qos, NULL);
  dds_delete_qos(qos);
  check(e, kind == kReader ? "reader" : "writer");
  return e;
}

/* Takes one sample of reader_ on loan, runs the body with it as name_, and sets taken_. */
#define TAKE_ONE(reader_, type_, name_, ...)              \
  do {                                                    \
    void* samples_[1] = {NULL};                           \
    dds_sample_info_t info_[1];                           \
    if (dds_take((reader_), samples_, info_, 1, 1) > 0) { \
      if (info_[0].valid_data) {                          \
        const type_* name_ = samples_[0];                 \
        __VA_ARGS__;                                      \
      }                                                   \
      dds_return_loan((reader_), samples_, 1);            \
      taken_ = 1;                                         \
    }                                                     \
  } while (0)

static void set_yaw(geometry_msgs_msg_Quaternion* q, double yaw) {
  q->x = 0;
  q->y = 0;
  q->z = sin(yaw / 2);
  q->w = cos(yaw / 2);
}

static int matched(dds_entity_t w) {
  dds_publication_matched_status_t st;
  return dds_get_publication_matched_status(w, &st) == 0 ? (int)st.current_count : 0;
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: cyclone_robot DOMAIN MOUNT_Z\n");
    return 2;
  }
  const int domain = atoi(argv[1]);
  const double mount_z = atof(argv[2]);
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);

  dds_entity_t p = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
  check(p, "participant");

  dds_entity_t sim_points = endpoint(kReader, p,
                                     topic(p, &gpmppi_msgs_msg_PointCloud_desc,
                                           "gpmppi_msgs::msg::dds_::PointCloud_", "rt/sim/points"),
                                     kReliable, 1);
  dds_entity_t sim_odom = endpoint(
      kReader, p,
      topic(p, &gpmppi_msgs_msg_Odometry_desc, "gpmppi_msgs::msg::dds_::Odometry_", "rt/sim/odom"),
      kReliable, 10);
  dds_entity_t sim_goal =
      endpoint(kReader, p,
               topic(p, &gpmppi_msgs_msg_Goal_desc, "gpmppi_msgs::msg::dds_::Goal_", "rt/sim/goal"),
               kReliable | kLatched, 1);
  dds_entity_t sim_cmd = endpoint(
      kWriter, p,
      topic(p, &geometry_msgs_msg_Twist_desc, "geometry_msgs::msg::dds_::Twist_", "rt/sim/cmd_vel"),
      kReliable, 1);

  dds_entity_t tf_topic =
      topic(p, &tf2_msgs_msg_TFMessage_desc, "tf2_msgs::msg::dds_::TFMessage_", "rt/tf");
  dds_entity_t points =
      endpoint(kWriter, p,
               topic(p, &sensor_msgs_msg_PointCloud2_desc, "sensor_msgs::msg::dds_::PointCloud2_",
                     "rt/velodyne_points"),
               0, 5); /* a LiDAR driver's sensor-data QoS */
  dds_entity_t odom =
      endpoint(kWriter, p,
               topic(p, &nav_msgs_msg_Odometry_desc, "nav_msgs::msg::dds_::Odometry_", "rt/odom"),
               kReliable, 10);
  dds_entity_t tf = endpoint(kWriter, p, tf_topic, kReliable, 100);
  dds_entity_t tf_static = endpoint(
      kWriter, p,
      topic(p, &tf2_msgs_msg_TFMessage_desc, "tf2_msgs::msg::dds_::TFMessage_", "rt/tf_static"),
      kReliable | kLatched, 1);
  dds_entity_t goal = endpoint(kWriter, p,
                               topic(p, &geometry_msgs_msg_PoseStamped_desc,
                                     "geometry_msgs::msg::dds_::PoseStamped_", "rt/goal_pose"),
                               kReliable, 1);
  dds_entity_t cmd = endpoint(
      kReader, p,
      topic(p, &geometry_msgs_msg_Twist_desc, "geometry_msgs::msg::dds_::Twist_", "rt/cmd_vel"),
      kReliable, 10);
  dds_entity_t grid =
      endpoint(kReader, p,
               topic(p, &nav_msgs_msg_OccupancyGrid_desc, "nav_msgs::msg::dds_::OccupancyGrid_",
                     "rt/gpmppi/costmap_grid"),
               kReliable, 1);
  dds_entity_t path = endpoint(
      kReader, p, topic(p, &nav_msgs_msg_Path_desc, "nav_msgs::msg::dds_::Path_", "rt/gpmppi/path"),
      kReliable, 1);

  /* The mount, latched, as robot_state_publisher sends it. */
  {
    geometry_msgs_msg_TransformStamped t;
    memset(&t, 0, sizeof t);
    t.header.frame_id = "base_link";
    t.child_frame_id = "velodyne";
    t.transform.translation.z = mount_z;
    t.transform.rotation.w = 1;
    tf2_msgs_msg_TFMessage m = {.transforms = {._maximum = 1, ._length = 1, ._buffer = &t}};
    check(dds_write(tf_static, &m), "write tf_static");
  }
  printf("ready\n");
  fflush(stdout);

  unsigned long clouds = 0, odoms = 0, cmds = 0, grids = 0, paths = 0;
  int goal_sent = 0, have_goal = 0;
  dds_time_t goal_matched_at = 0;
  gpmppi_msgs_msg_Goal the_goal;
  /* What the last OccupancyGrid and Path held. */
  unsigned grid_w = 0, grid_h = 0, grid_len = 0, unknown = 0, free_ = 0, lethal = 0, mid = 0,
           bad = 0;
  float grid_res = 0;
  char grid_frame[32] = "", path_frame[32] = "";
  unsigned path_poses = 0;
  int path_finite = 1;
  double path_x0 = NAN, path_y0 = NAN, robot_x = NAN, robot_y = NAN;

  while (!stopping) {
    int taken_ = 0;
    TAKE_ONE(sim_points, gpmppi_msgs_msg_PointCloud, c, {
      /* The simulator's points are x, y, z, intensity float32s: the cloud's data as they lie. */
      const size_t bytes = (size_t)c->count * sizeof c->points[0];
      sensor_msgs_msg_PointField fields[4];
      const char* names[4] = {"x", "y", "z", "intensity"};
      for (int f = 0; f < 4; ++f) {
        fields[f].name = (char*)names[f];
        fields[f].offset = 4 * f;
        fields[f].datatype = 7; /* FLOAT32 */
        fields[f].count = 1;
      }
      sensor_msgs_msg_PointCloud2 m;
      memset(&m, 0, sizeof m);
      m.header.stamp.sec = c->stamp.sec;
      m.header.stamp.nanosec = c->stamp.nanosec;
      m.header.frame_id = "velodyne";
      m.height = 1;
      m.width = c->count;
      m.fields._maximum = m.fields._length = 4;
      m.fields._buffer = fields;
      m.is_bigendian = false;
      m.point_step = 16;
      m.row_step = 16 * c->count;
      m.data._maximum = m.data._length = (uint32_t)bytes;
      m.data._buffer = (uint8_t*)c->points;
      m.is_dense = true;
      check(dds_write(points, &m), "write points");
      ++clouds;
    });
    TAKE_ONE(sim_odom, gpmppi_msgs_msg_Odometry, o, {
      nav_msgs_msg_Odometry m;
      memset(&m, 0, sizeof m);
      m.header.stamp.sec = o->stamp.sec;
      m.header.stamp.nanosec = o->stamp.nanosec;
      m.header.frame_id = "odom";
      m.child_frame_id = "base_link";
      m.pose.pose.position.x = o->x;
      m.pose.pose.position.y = o->y;
      set_yaw(&m.pose.pose.orientation, o->yaw);
      m.twist.twist.linear.x = o->linear_velocity;
      m.twist.twist.angular.z = o->angular_velocity;
      check(dds_write(odom, &m), "write odom");
      geometry_msgs_msg_TransformStamped t;
      memset(&t, 0, sizeof t);
      t.header = m.header;
      t.child_frame_id = "base_link";
      t.transform.translation.x = o->x;
      t.transform.translation.y = o->y;
      t.transform.rotation = m.pose.pose.orientation;
      tf2_msgs_msg_TFMessage tm = {.transforms = {._maximum = 1, ._length = 1, ._buffer = &t}};
      check(dds_write(tf, &tm), "write tf");
      robot_x = o->x;
      robot_y = o->y;
      ++odoms;
    });
    TAKE_ONE(sim_goal, gpmppi_msgs_msg_Goal, g, {
      the_goal = *g;
      have_goal = 1;
    });
    TAKE_ONE(cmd, geometry_msgs_msg_Twist, t, {
      check(dds_write(sim_cmd, t), "write sim cmd_vel");
      ++cmds;
    });
    TAKE_ONE(grid, nav_msgs_msg_OccupancyGrid, g, {
      ++grids;
      grid_w = g->info.width;
      grid_h = g->info.height;
      grid_res = g->info.resolution;
      grid_len = g->data._length;
      snprintf(grid_frame, sizeof grid_frame, "%s", g->header.frame_id);
      unknown = free_ = lethal = mid = bad = 0;
      for (uint32_t k = 0; k < g->data._length; ++k) {
        const int v = g->data._buffer[k];
        if (v == -1) {
          ++unknown;
        } else if (v == 0) {
          ++free_;
        } else if (v == 100) {
          ++lethal;
        } else if (v > 0 && v < 100) {
          ++mid;
        } else {
          ++bad;
        }
      }
    });
    TAKE_ONE(path, nav_msgs_msg_Path, m, {
      ++paths;
      path_poses = m->poses._length;
      snprintf(path_frame, sizeof path_frame, "%s", m->header.frame_id);
      for (uint32_t k = 0; k < m->poses._length; ++k) {
        const geometry_msgs_msg_Pose* q = &m->poses._buffer[k].pose;
        if (!isfinite(q->position.x) || !isfinite(q->position.y) || !isfinite(q->orientation.w)) {
          path_finite = 0;
        }
      }
      if (m->poses._length > 0) {
        path_x0 = m->poses._buffer[0].pose.position.x;
        path_y0 = m->poses._buffer[0].pose.position.y;
      }
    });
    /* RViz's goal is volatile: sent once the stack's reader is there. */
    if (have_goal && !goal_sent && matched(goal) > 0) {
      if (goal_matched_at == 0) goal_matched_at = dds_time();
      if (dds_time() - goal_matched_at > DDS_MSECS(500)) {
        geometry_msgs_msg_PoseStamped m;
        memset(&m, 0, sizeof m);
        m.header.frame_id = "odom";
        m.pose.position.x = the_goal.x;
        m.pose.position.y = the_goal.y;
        set_yaw(&m.pose.orientation, the_goal.yaw);
        check(dds_write(goal, &m), "write goal");
        goal_sent = 1;
        printf("goal sent %g,%g\n", the_goal.x, the_goal.y);
        fflush(stdout);
      }
    }
    if (!taken_) dds_sleepfor(DDS_MSECS(1));
  }
  printf(
      "robot: clouds=%lu odoms=%lu cmds=%lu goal_sent=%d grids=%lu grid=%ux%u res=%g len=%u "
      "frame=%s unknown=%u free=%u lethal=%u mid=%u bad=%u paths=%lu poses=%u path_frame=%s "
      "path_finite=%d path_start=%g,%g robot=%g,%g\n",
      clouds, odoms, cmds, goal_sent, grids, grid_w, grid_h, grid_res, grid_len, grid_frame,
      unknown, free_, lethal, mid, bad, paths, path_poses, path_frame, path_finite, path_x0,
      path_y0, robot_x, robot_y);
  fflush(stdout);
  dds_delete(p);
  return 0;
}
