# Installs the built project into a scratch prefix and imports the installed module from there
# through PYTHONPATH (the build tree's module is not on the path): it must be the installed one,
# and it must read a real clip.
file(REMOVE_RECURSE ${WORK_DIR})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${SWEEPWATCH_BINARY_DIR} --prefix ${WORK_DIR}/prefix RESULT_VARIABLE rc)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
set(site ${WORK_DIR}/prefix/${MODULE_DIR})
file(GLOB installed ${site}/sweepwatch*.so)
if(NOT installed)
  message(FATAL_ERROR "no sweepwatch module installed in ${site}")
endif()
set(script [=[
import os, sys, sweepwatch
site = os.path.realpath(sys.argv[1])
assert os.path.realpath(sweepwatch.__file__).startswith(site + os.sep), sweepwatch.__file__
clip = os.path.join(sys.argv[2], "mocap/cmu/07_01.bvh")
frames_line = next(l for l in open(clip) if l.startswith("Frames:"))
expected = int(frames_line.split()[1]) - 1  # a CMU file's first frame is an added T-pose, dropped
n = len(sweepwatch.read(clip))
assert n == expected, (n, expected)
print("installed module", sweepwatch.__file__, "read", n, "frames")
]=])
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH PYTHONPATH=${site} ${PYTHON} -c "${script}" ${site} ${DATA_DIR}
                WORKING_DIRECTORY ${WORK_DIR}  # not the build tree: python -c puts the current folder on sys.path
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(rc)
  message(FATAL_ERROR "importing the installed module failed: ${rc}")
endif()
