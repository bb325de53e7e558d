name: big
scenario: ../ground_test_fov30.yaml
random:
  samples: 1000000
  axes: {duration_s: {uniform: [1, 2]}}
seeds: 1000000
