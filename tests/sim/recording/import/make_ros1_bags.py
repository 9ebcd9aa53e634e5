#!/usr/bin/python3
"""Writes the ROS 1 bag fixtures of the importer tests with Debian's python3-rosbag, an
independent writer of the format (the importer reads through the C++ rosbag_storage).

  make_ros1_bags.py OUT_DIR

OUT_DIR/sensors_{none,bz2,lz4}.bag  radar, lidar, odometry, IMU and tf, one chunk compression
                                    each (values listed in ros1_bag_import_test.cpp)
OUT_DIR/zero_stamps.bag             a TI radar moving at 0.5 m/s along x past static walls,
                                    header stamps zero, no odometry, no tf
OUT_DIR/imu_base_link.bag          a TI radar whose clouds leave frame_id unset and an IMU in frame
                                    base_link; no odometry, no tf
OUT_DIR/truncated.bag               sensors_none.bag cut short (its index is lost)
OUT_DIR/unknown_compression.bag     sensors_bz2.bag with its second chunk marked "xz2"
OUT_DIR/long_drive.bag              60 s of a TI radar (10 Hz, 64 points) and a lidar (5 Hz, 4,000
                                    points) with odometry: an import long enough to be killed
"""
import math
import struct
import sys

import genpy
import rosbag
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Imu, PointCloud2, PointField
from std_msgs.msg import String
from tf2_msgs.msg import TFMessage

T0 = 1700000000.0  # s, the bag's clock


def stamp(t):
    return genpy.Time.from_sec(t)


def cloud(t, frame, names, types, rows):
    """A PointCloud2 of `rows` (tuples) with fields `names` of struct formats `types`."""
    msg = PointCloud2()
    if t is not None:
        msg.header.stamp = stamp(t)
    msg.header.frame_id = frame
    offset = 0
    datatype = {'f': PointField.FLOAT32, 'H': PointField.UINT16, 'd': PointField.FLOAT64}
    for name, fmt in zip(names, types):
        msg.fields.append(PointField(name=name, offset=offset, datatype=datatype[fmt], count=1))
        offset += struct.calcsize(fmt)
    msg.point_step = offset
    msg.height = 1
    msg.width = len(rows)
    msg.row_step = offset * len(rows)
    msg.is_bigendian = False
    msg.is_dense = True
    msg.data = b''.join(struct.pack('<' + ''.join(types), *row) for row in rows)
    return msg


def transform(parent, child, xyz, yaw, t):
    ts = TransformStamped()
    ts.header.stamp = stamp(t)
    ts.header.frame_id = parent
    ts.child_frame_id = child
    ts.transform.translation.x, ts.transform.translation.y, ts.transform.translation.z = xyz
    ts.transform.rotation.z = math.sin(yaw / 2)
    ts.transform.rotation.w = math.cos(yaw / 2)
    return ts


def odometry(t, x):
    """base_link at x along the odom frame's x axis, facing along it."""
    odom = Odometry()
    odom.header.stamp = stamp(t)
    odom.header.frame_id = 'odom'
    odom.child_frame_id = 'base_link'
    odom.pose.pose.position.x = x
    odom.pose.pose.orientation.w = 1.0
    return odom


def write_sensors(path, compression):
    # Small chunks (4 KiB), so that a bag holds several and salvage has whole ones to keep.
    with rosbag.Bag(path, 'w', compression=compression, chunk_threshold=4096) as bag:
        static = TFMessage(transforms=[
            transform('base_link', 'ti_mmwave_0', (0.2, 0.0, 0.3), 0.0, T0),
            transform('base_link', 'velodyne', (0.0, 0.0, 0.5), 0.0, T0),
            transform('base_link', 'imu_link', (0.0, 0.0, 0.1), math.pi / 2, T0)])
        bag.write('/tf_static', static, stamp(T0))
        for k in range(5):  # radar: 10 Hz, 3 points a frame
            t = T0 + 0.1 * k
            rows = [(1.0 + k, 0.5, 0.1, 12.5 + k, -0.25), (2.0, -1.0, 0.0, 20.0, 0.5),
                    (3.0, 0.0, -0.2, 8.0, 0.0)]
            bag.write('/ti_mmwave/radar_scan_pcl',
                      cloud(t, 'ti_mmwave_0', ['x', 'y', 'z', 'intensity', 'velocity'],
                            'fffff', rows), stamp(t + 0.01))
        for k in range(3):  # lidar: 5 Hz, Velodyne's fields
            t = T0 + 0.2 * k
            rows = [(4.0, 0.0, 0.0, 255.0, 7), (0.0, 4.0, 0.5, 51.0, 15)]
            bag.write('/velodyne_points',
                      cloud(t, 'velodyne', ['x', 'y', 'z', 'intensity', 'ring'], 'ffffH', rows),
                      stamp(t + 0.01))
        for k in range(10):  # odometry: 20 Hz, 1 m/s along x
            t = T0 + 0.05 * k
            bag.write('/odom', odometry(t, 0.05 * k), stamp(t + 0.001))
        for k in range(4):  # IMU turned 90 degrees: its x is the body's y
            t = T0 + 0.1 * k
            imu = Imu()
            imu.header.stamp = stamp(t)
            imu.header.frame_id = 'imu_link'
            imu.orientation.w = 1.0
            imu.angular_velocity.z = 0.1
            imu.linear_acceleration.x = 1.0
            imu.linear_acceleration.z = 9.81
            bag.write('/imu/data', imu, stamp(t + 0.002))
        bag.write('/chatter', String(data='not a sensor'), stamp(T0 + 0.3))


def write_zero_stamps(path):
    """A radar moving at v = 0.5 m/s along x through a 6 m wide corridor of static points:
    each point's radial velocity is -u . v, its header stamp zero (the bag's record time is
    the only clock)."""
    walls = [(x * 0.25, y) for x in range(-8, 48) for y in (-3.0, 3.0)]
    walls += [(12.0, y * 0.25) for y in range(-12, 13)]
    v = 0.5
    with rosbag.Bag(path, 'w') as bag:
        for k in range(40):
            t = T0 + 0.1 * k
            sx = v * 0.1 * k
            rows = []
            for wx, wy in walls:
                x, y = wx - sx, wy
                r = math.hypot(x, y)
                if x <= 0.3 or r > 6.0 or abs(math.atan2(y, x)) > math.radians(60):
                    continue
                vr = -(x / r) * v
                rows.append((x, y, 0.0, 15.0, vr))
            bag.write('/ti_mmwave/radar_scan_pcl',
                      cloud(None, 'ti_mmwave_0', ['x', 'y', 'z', 'intensity', 'velocity'],
                            'fffff', rows), stamp(t))


def write_imu_base_link(path):
    """ti_mmwave_rospkg beside an IMU driver: the radar's clouds carry no frame_id, the IMU's
    is base_link, and the bag has neither odometry nor tf."""
    with rosbag.Bag(path, 'w') as bag:
        for k in range(5):  # radar: 10 Hz
            t = T0 + 0.1 * k
            rows = [(2.0, 0.5, 0.0, 15.0, 0.0), (3.0, -1.0, 0.1, 9.0, -0.1)]
            bag.write('/ti_mmwave/radar_scan_pcl',
                      cloud(t, '', ['x', 'y', 'z', 'intensity', 'velocity'], 'fffff', rows),
                      stamp(t + 0.01))
        for k in range(10):  # IMU: 20 Hz, turning at 0.2 rad/s
            t = T0 + 0.05 * k
            imu = Imu()
            imu.header.stamp = stamp(t)
            imu.header.frame_id = 'base_link'
            imu.orientation.w = 1.0
            imu.angular_velocity.z = 0.2
            imu.linear_acceleration.z = 9.81
            bag.write('/imu/data', imu, stamp(t + 0.002))


def write_long_drive(path):
    with rosbag.Bag(path, 'w') as bag:
        bag.write('/tf_static', TFMessage(transforms=[
            transform('base_link', 'ti_mmwave_0', (0.2, 0.0, 0.3), 0.0, T0),
            transform('base_link', 'velodyne', (0.0, 0.0, 0.5), 0.0, T0)]), stamp(T0))
        radar_rows = [(2.0 + 0.1 * i, 0.05 * i - 1.6, 0.0, 10.0, 0.0) for i in range(64)]
        lidar_rows = [(5.0 * math.cos(0.00157 * i), 5.0 * math.sin(0.00157 * i), 0.1, 80.0, i % 16)
                      for i in range(4000)]
        lidar = cloud(None, 'velodyne', ['x', 'y', 'z', 'intensity', 'ring'], 'ffffH', lidar_rows)
        for k in range(600):  # 60 s: radar at 10 Hz, lidar at 5 Hz, odometry at 10 Hz
            t = T0 + 0.1 * k
            bag.write('/ti_mmwave/radar_scan_pcl',
                      cloud(t, 'ti_mmwave_0', ['x', 'y', 'z', 'intensity', 'velocity'], 'fffff',
                            radar_rows), stamp(t + 0.01))
            if k % 2 == 0:
                lidar.header.stamp = stamp(t)
                bag.write('/velodyne_points', lidar, stamp(t + 0.01))
            bag.write('/odom', odometry(t, 0.05 * k), stamp(t + 0.001))


def main():
    out = sys.argv[1]
    for compression in ('none', 'bz2', 'lz4'):
        write_sensors('%s/sensors_%s.bag' % (out, compression), compression)
    write_zero_stamps(out + '/zero_stamps.bag')
    write_imu_base_link(out + '/imu_base_link.bag')
    write_long_drive(out + '/long_drive.bag')
    data = open(out + '/sensors_none.bag', 'rb').read()
    open(out + '/truncated.bag', 'wb').write(data[:len(data) * 2 // 3])
    data = open(out + '/sensors_bz2.bag', 'rb').read()
    first = data.find(b'compression=bz2')
    second = data.find(b'compression=bz2', first + 1)
    assert second > first >= 0
    open(out + '/unknown_compression.bag', 'wb').write(
        data[:second] + b'compression=xz2' + data[second + 15:])


if __name__ == '__main__':
    main()
