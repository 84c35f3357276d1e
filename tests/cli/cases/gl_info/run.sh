# cli.gl_info: sourced by tests/cli/harness.sh in a scratch directory that holds this folder's
# fixtures (see tests/cli/lib.sh for run, contains, json, py ...).
run 0 info --gl
contains out.txt "backend: osmesa"
contains out.txt "4.5 (Core Profile)"
run 0 info --gl egl --json
json out.txt "assert d['backend']=='egl' and '4.5' in d['version'] and d['platform'] in ('surfaceless','device'), d"
run 2 info --gl vulkan
contains err.txt "--gl vulkan: expected osmesa or egl"
run 2 info
contains err.txt "give a FILE to describe, or --gl"
