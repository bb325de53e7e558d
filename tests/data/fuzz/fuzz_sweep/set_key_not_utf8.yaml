name: l
scenario: ../ground_test_fov30.yaml
set:
 ê: