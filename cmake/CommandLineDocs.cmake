# Run after an executable links (app/CMakeLists.txt): its bash completion and its man page, both
# made from what its --help prints, so that they say what the program takes.
#   -DEXE=program -DNAME=name -DOUT=folder -DDESCRIPTION=text [-DHELP2MAN=help2man]
# Writes OUT/bash-completion/completions/NAME and, with help2man, OUT/man/man1/NAME.1 with a
# COMMANDS section holding each command's --help.

# help(TEXT_VAR ARGS...): the program's --help for the command ARGS.
function(help out)
  execute_process(COMMAND ${EXE} ${ARGN} --help OUTPUT_VARIABLE text RESULT_VARIABLE failed
                  ERROR_QUIET)
  if(failed)
    message(FATAL_ERROR "${EXE} ${ARGN} --help failed (${failed})")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# parse(TEXT OPTIONS_VAR COMMANDS_VAR): the options (CLI11's "  -c,--count" lines) and the
# commands (the lines under CLI11's "Subcommands:") a --help lists.
function(parse text options_var commands_var)
  string(REPLACE "\n" ";" lines "${text}")
  set(options "")
  set(commands "")
  set(in_commands FALSE)
  foreach(line IN LISTS lines)
    if(line MATCHES "^[A-Z][A-Za-z ]*:")
      set(in_commands FALSE)
      if(line MATCHES "^Subcommands:")
        set(in_commands TRUE)
      endif()
    elseif(in_commands AND line MATCHES "^  ([a-z][a-z0-9-]*)")
      list(APPEND commands ${CMAKE_MATCH_1})
    elseif(line MATCHES "^  (-[A-Za-z0-9],)?(--[A-Za-z0-9][-A-Za-z0-9]*)")
      if(CMAKE_MATCH_1)
        string(REPLACE "," "" short "${CMAKE_MATCH_1}")
        list(APPEND options ${short})
      endif()
      list(APPEND options ${CMAKE_MATCH_2})
    endif()
  endforeach()
  set(${options_var} "${options}" PARENT_SCOPE)
  set(${commands_var} "${commands}" PARENT_SCOPE)
endfunction()

# roff(TEXT_VAR): a --help as verbatim man page text.
function(roff var)
  string(REPLACE "\\" "\\\\" text "${${var}}")
  string(REGEX REPLACE "(^|\n)([.'])" "\\1\\\\&\\2" text "${text}")
  set(${var} "${text}" PARENT_SCOPE)
endfunction()

# The commands, two levels deep (`shr dataset validate`), with their words for completion.
help(top)
parse("${top}" top_options commands)
list(JOIN commands " " top_words)
list(JOIN top_options " " top_option_words)
set(cases "    \"\") words=\"${top_words} ${top_option_words}\" ;;\n")
set(known "")
set(man_commands "")
set(queue ${commands})
while(queue)
  list(POP_FRONT queue command)
  string(REPLACE " " ";" args "${command}")
  help(text ${args})
  parse("${text}" options subcommands)
  set(words ${options})
  foreach(sub IN LISTS subcommands)
    list(APPEND words ${sub})
    list(APPEND queue "${command} ${sub}")
  endforeach()
  list(JOIN words " " words)
  string(APPEND cases "    \"${command}\") words=\"${words}\" ;;\n")
  list(APPEND known "${command}")
  roff(text)
  string(APPEND man_commands ".SS \"${NAME} ${command}\"\n.nf\n${text}.fi\n")
endwhile()
list(TRANSFORM known PREPEND "\"")
list(TRANSFORM known APPEND "\"")
list(JOIN known "|" known_pattern)

# The words before the cursor name the command being completed (a program without commands has
# only its options).
set(walk "")
if(known)
  set(walk "  for ((i = 1; i < COMP_CWORD; ++i)); do
    word=\${COMP_WORDS[i]}
    [[ \$word == -* ]] && continue
    case \"\${command:+\$command }\$word\" in
      ${known_pattern}) command=\"\${command:+\$command }\$word\" ;;
    esac
  done
")
endif()
set(function_name "_${NAME}")
string(REPLACE "-" "_" function_name "${function_name}")
file(WRITE ${OUT}/bash-completion/completions/${NAME}
"# bash completion for ${NAME}: its commands and options, made from its --help when it was built.
${function_name}() {
  local cur=\${COMP_WORDS[COMP_CWORD]} command=\"\" word words i
${walk}  case \"\$command\" in
${cases}  esac
  COMPREPLY=(\$(compgen -W \"\$words\" -- \"\$cur\"))
  # Not an option nor a command: a file (a dataset folder, a sample, a model).
  ((\${#COMPREPLY[@]})) || COMPREPLY=(\$(compgen -f -- \"\$cur\"))
}
complete -o filenames -F ${function_name} ${NAME}
")

if(HELP2MAN)
  # The page is named NAME (help2man would take the first word of --version: shr-studio).
  execute_process(COMMAND ${EXE} --version OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REGEX REPLACE "^[^ ]+" "${NAME}" version "${version}")
  file(MAKE_DIRECTORY ${OUT}/man/man1)
  set(include ${OUT}/man/${NAME}.h2m)
  file(WRITE ${include} "[COMMANDS]\n${man_commands}")
  execute_process(COMMAND ${HELP2MAN} --no-info --name=${DESCRIPTION} --version-string=${version}
                          --include=${include} --output=${OUT}/man/man1/${NAME}.1 ${EXE}
                  RESULT_VARIABLE failed)
  if(failed)
    message(FATAL_ERROR "help2man failed on ${EXE}")
  endif()
endif()
