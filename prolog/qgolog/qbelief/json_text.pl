:- module(qgolog_qbelief_json_text,
          [ utf8_file_text/2,           % +File, -Text
            data_file_problem/2,        % +File, -Why
            json_text_dict/3            % +Text, -Dict, -Why
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> The text of a UTF-8 data file, checked

Opening a file with encoding(utf8) and reading it prints a warning for
every byte sequence that is not UTF-8 and goes on with replacement
characters.  The data files of QGolog (scales, scenarios) are read with
utf8_file_text/2 instead, which fails on such a file, so that the
caller can say so in one clear message.  data_file_problem/2 tells a
missing file from a directory or a device, and json_text_dict/3 parses
JSON and reports a syntax error or a repeated key as a term the caller
puts in its own message.
*/

:- use_module(library(readutil)).
:- use_module(library(utf8)).
:- use_module(library(http/json)).

%!  utf8_file_text(+File, -Text:string) is semidet.
%
%   Text is the content of File decoded as UTF-8; fails if the bytes
%   are not UTF-8.

utf8_file_text(File, Text) :-
    read_file_to_codes(File, Bytes, [type(binary)]),
    phrase(utf8_codes(Codes), Bytes),
    !,
    string_codes(Text, Codes).

%!  data_file_problem(+File, -Why) is semidet.
%
%   Why File cannot be read as a data file: `directory` (a directory),
%   `not_regular` (it exists but is no regular file, e.g. /dev/null or
%   a pipe), `no_file` (nothing of that name) or `no_permission`.
%   Fails when File is a readable regular file.

data_file_problem(File, Why) :-
    (   exists_directory(File)
    ->  Why = directory
    ;   exists_file(File)
    ->  \+ access_file(File, read),
        Why = no_permission
    ;   access_file(File, exist)
    ->  Why = not_regular
    ;   Why = no_file
    ).

%!  json_text_dict(+Text, -Dict, -Why) is det.
%
%   Parse Text as JSON (strings as atoms).  Why is `ok` with Dict bound,
%   `json(What)` for a syntax error or `duplicate_key(Key)` for an
%   object that repeats a key.

json_text_dict(Text, Dict, Why) :-
    catch(( atom_json_dict(Text, Dict0, [value_string_as(atom)]),
            Why0 = ok
          ),
          Error,
          json_error_why(Error, Why0)),
    (   Why0 == ok
    ->  Dict = Dict0
    ;   true
    ),
    Why = Why0.

json_error_why(error(syntax_error(What), _), json(What)) :-
    !.
json_error_why(error(duplicate_key(Key), _), duplicate_key(Key)) :-
    !.
json_error_why(E, _) :-
    throw(E).
