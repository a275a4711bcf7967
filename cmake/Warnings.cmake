# Project code builds with every warning as an error (issue 2). Third-party headers are included as
# SYSTEM so their warnings stay theirs.
function(sketchform_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror -Wshadow -Wconversion
                                           -Wno-sign-conversion
                                           # sqrt never needs to set errno here, and the errno path
                                           # keeps the generators' loops from vectorizing.
                                           -fno-math-errno)
endfunction()
