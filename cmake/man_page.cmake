# cmake -DHELP2MAN=... -DPROGRAM=... -DPAGE=... -DNAME=... -DVERSION=... [-DCOMMAND=...]
#       -DOUT=<page>.1.gz -P man_page.cmake
# One man page from a program's --help (or `PROGRAM COMMAND --help`), named PAGE, gzipped.
cmake_minimum_required(VERSION 3.25)
set(help_option --help)
if(COMMAND)
  set(help_option "${COMMAND} --help")
endif()
get_filename_component(dir ${OUT} DIRECTORY)
set(page ${dir}/${PAGE}.1)
file(MAKE_DIRECTORY ${dir})
execute_process(
  COMMAND ${HELP2MAN} --no-info --no-discard-stderr --name=@PAGE_NAME@ --version-string=${VERSION} --help-option=${help_option}
          --output=${page} ${PROGRAM}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "help2man failed on ${PROGRAM} ${help_option}")
endif()
# help2man names the page after the executable (a command's page is `couplet-COMMAND`) and
# would re-encode a UTF-8 description as Latin-1, so the NAME line is written here.
file(READ ${page} text)
get_filename_component(program_name ${PROGRAM} NAME)
string(REPLACE "\n.SH NAME\n${program_name} \\- @PAGE_NAME@\n" "\n.SH NAME\n${PAGE} \\- ${NAME}\n"
       text "${text}")
file(WRITE ${page} "${text}")
execute_process(COMMAND gzip -9nf ${page} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gzip failed on ${page}")
endif()
