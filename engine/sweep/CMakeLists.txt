vtr_library(vtr_sweep
  parameter_axes.cc
  progress_meter.cc
  run_program.cc
  slurm_client.cc
  slurm_job_scripts.cc
  sweep_executor.cc
  sweep_plan.cc
  sweep_record.cc
  sweep_spec.cc)
target_link_libraries(vtr_sweep PUBLIC vtr_engine)
