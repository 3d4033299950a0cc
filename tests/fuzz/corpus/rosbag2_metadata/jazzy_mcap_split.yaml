rosbag2_bagfile_information:
  version: 8
  storage_identifier: mcap
  relative_file_paths:
    - "run_0.mcap"
    - 'run_1.mcap'
  message_count: 1200
  compression_format: zstd
  compression_mode: FILE
  custom_data: ~
  ros_distro: jazzy
