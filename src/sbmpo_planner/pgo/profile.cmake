# cmake -DACTION=clear -DDIR=<dir> -P profile.cmake: removes the profiles (.gcda) under DIR.
# cmake -DACTION=copy -DDIR=<dir> -DTO=<dir> -P profile.cmake: copies each profile under DIR into
# TO, where the optimised library's object of the same source looks for it.
file(GLOB_RECURSE profiles "${DIR}/*.gcda")
if(ACTION STREQUAL "clear")
  if(profiles)
    file(REMOVE ${profiles})
  endif()
elseif(ACTION STREQUAL "copy")
  if(NOT profiles)
    message(FATAL_ERROR "SBMPO_PGO: the training run wrote no profile under ${DIR}")
  endif()
  file(MAKE_DIRECTORY "${TO}")
  file(COPY ${profiles} DESTINATION "${TO}")
else()
  message(FATAL_ERROR "profile.cmake: ACTION must be clear or copy")
endif()
