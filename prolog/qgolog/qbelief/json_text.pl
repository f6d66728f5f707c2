:- module(qgolog_qbelief_json_text,
          [ utf8_file_text/2            % +File, -Text
          ]).

/** <module> The text of a UTF-8 file, checked

Opening a file with encoding(utf8) and reading it prints a warning for
every byte sequence that is not UTF-8 and goes on with replacement
characters.  The data files of QGolog (scales, scenarios) are read with
utf8_file_text/2 instead, which fails on such a file, so that the
caller can say so in one clear message.
*/

:- use_module(library(readutil)).
:- use_module(library(utf8)).

%!  utf8_file_text(+File, -Text:string) is semidet.
%
%   Text is the content of File decoded as UTF-8; fails if the bytes
%   are not UTF-8.

utf8_file_text(File, Text) :-
    read_file_to_codes(File, Bytes, [type(binary)]),
    phrase(utf8_codes(Codes), Bytes),
    !,
    string_codes(Text, Codes).
