:- module(test_docs_commands, []).

/*  Every `bin/qgolog ...` command that README.md and the docs/ pages show runs
    as shown: it ends with the status the text gives ("(exit status 1)"
    below it, else 0), and where the text shows its output (a command
    written `$ bin/qgolog ...` followed by output lines), the first line
    shown is the first line printed (on standard output, or on standard
    error when nothing went to standard output), spaces folded.

    Commands are run in this process (qgolog_main/2) from the top
    directory; commands written as code spans in the text count too
    (status 0).  Not run: usage lines (with `[` options or a word in
    capitals such as FILE or COMMAND), `serve`
    (it does not end), commands naming a file the repository does not
    have (bad.pl, outcomes.txt, s.json: the text shows how to write one),
    and the full paper setting (`--plot`, minutes; docs/EXPERIMENTS.md
    gives its figures, test_experiments checks the counting).  `--out F`
    writes into a temporary directory instead.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(dcg/basics)).
:- use_module(cli_capture).

top_dir(Top) :-
    absolute_file_name(qgolog(.), Top, [file_type(directory)]).

%   doc_command(-Where, -Args, -Status, -FirstOutput): a command shown in
%   the documents (Where is File:Line), its arguments, the status the
%   text gives and the first output line it shows (`none` if none).
doc_command(File:Line, Args, Status, First) :-
    top_dir(Top),
    (   File = 'README.md'
    ;   directory_file_path(Top, docs, Docs),
        directory_files(Docs, Names),
        member(Name, Names),
        file_name_extension(_, md, Name),
        atom_concat('docs/', Name, File)
    ),
    directory_file_path(Top, File, Path),
    read_file_to_string(Path, Text, []),
    split_string(Text, "\n", "", Lines),
    nth1(Line, Lines, L),
    (   command_line(L, Dollar, Command),
        runnable(Top, Command),
        command_args(Command, Args),
        Line1 is Line + 1,
        shown_after(Lines, Line1, Shown),
        expected_status(Shown, Status),
        first_output(Dollar, Shown, First)
    ;   inline_command(L, Command),
        runnable(Top, Command),
        command_args(Command, Args),
        Status = 0,
        First = none
    ).

%   A command in the text as a code span: `bin/qgolog ...`.
inline_command(L, Command) :-
    sub_string(L, B, _, _, "`bin/qgolog "),
    B1 is B + 12,
    sub_string(L, B1, _, 0, Rest),
    once(sub_string(Rest, E, _, _, "`")),
    sub_string(Rest, 0, E, _, Command).

command_line(L, Dollar, Command) :-
    string_codes(L, Cs),
    phrase(( blanks_to_nl_free, opt_dollar(Dollar), "bin/qgolog ", string(C0),
             eos ), Cs),
    !,
    string_codes(C1, C0),
    (   sub_string(C1, B, _, _, "  #")
    ->  sub_string(C1, 0, B, _, C2)
    ;   C2 = C1
    ),
    normalize_space(string(Command), C2).

blanks_to_nl_free --> " ", !, blanks_to_nl_free.
blanks_to_nl_free --> [].

opt_dollar(true) --> "$ ", !.
opt_dollar(false) --> [].

runnable(Top, Command) :-
    \+ sub_string(Command, _, _, _, "["),

    \+ sub_string(Command, 0, _, _, "serve"),
    \+ sub_string(Command, _, _, _, "--plot"),
    command_args(Command, Args),
    \+ ( member(A, Args), placeholder(A) ),
    forall(( member(A, Args), named_file(A) ),
           ( directory_file_path(Top, A, P), exists_file(P) )).

%   COMMAND, FILE, N: a word to replace, not a command's word.
placeholder(A) :-
    atom_codes(A, Cs),
    Cs = [_|_],
    forall(member(C, Cs), code_type(C, upper)).

named_file(A) :-
    file_name_extension(_, Ext, A),
    memberchk(Ext, [pl, json, txt]),
    \+ sub_atom(A, _, _, _, '=').

%   The lines after a command up to a blank line or the next command.
shown_after(Lines, I, Shown) :-
    findall(L, ( nth1(J, Lines, L), J >= I ), After),
    take_shown(After, Shown).

take_shown([], []).
take_shown([L|Ls], Shown) :-
    (   ( normalize_space(string(""), L)
        ; command_line(L, _, _)
        ; sub_string(L, 0, _, _, "```")
        )
    ->  Shown = []
    ;   Shown = [L|Shown1],
        take_shown(Ls, Shown1)
    ).

expected_status(Shown, Status) :-
    (   member(L, Shown),
        sub_string(L, _, _, _, "(exit status 1)")
    ->  Status = 1
    ;   Status = 0
    ).

first_output(true, [L0|_], First) :-
    !,
    split_string(L0, "", " ", [L]),
    (   sub_string(L, B, _, _, "   (")
    ->  sub_string(L, 0, B, _, F0)
    ;   F0 = L
    ),
    normalize_space(string(First), F0).
first_output(_, _, none).

%   Split like a shell: words, 'quoted' words.
command_args(Command, Args) :-
    string_codes(Command, Cs),
    phrase(words(Args), Cs).

words([W|Ws]) --> blanks, word(Cs), { Cs \== [], atom_codes(W, Cs) }, !, words(Ws).
words([]) --> blanks.

word([C|Cs]) --> "'", quoted(Q), "'", !, word(Rest), { append(Q, Rest, [C|Cs]) }.
word([C|Cs]) --> [C], { C \== 0' , C \== 0'' }, !, word(Cs).
word([]) --> [].

quoted([C|Cs]) --> [C], { C \== 0'' }, !, quoted(Cs).
quoted([]) --> [].

%   --out NAME: a file of a temporary directory.
out_to(Dir, Args0, Args) :-
    (   append(B, ['--out', F|A], Args0)
    ->  file_base_name(F, Base),
        directory_file_path(Dir, Base, Out),
        append(B, ['--out', Out|A], Args)
    ;   Args = Args0
    ).

run_in_top(Args, Status, Out, Err) :-
    top_dir(Top),
    tmp_file(qgolog_docs, Dir),
    make_directory(Dir),
    out_to(Dir, Args, Args1),
    working_directory(Old, Top),
    call_cleanup(cli_run(Args1, Status, Out, Err),
                 ( working_directory(_, Old),
                   delete_directory_and_contents(Dir) )).

:- begin_tests(docs_commands).

test(commands_are_found) :-
    aggregate_all(count, doc_command(_, _, _, _), N),
    assertion(N >= 20).

test(command_runs_as_shown,
     [forall(doc_command(Where, Args, Expected, First))]) :-
    run_in_top(Args, Status, Out, Err),
    (   Status == Expected
    ->  true
    ;   format(user_error, "~w: ~q ended with ~w, the text says ~w~n~s~n",
               [Where, Args, Status, Expected, Err])
    ),
    assertion(Status == Expected),
    (   First == none
    ->  true
    ;   (   Out == ""
        ->  Shown = Err                 % "no execution" goes to stderr
        ;   Shown = Out
        ),
        split_string(Shown, "\n", "", [Line0|_]),
        normalize_space(string(Line), Line0),
        (   Line == First
        ->  true
        ;   format(user_error, "~w: first line ~q, the text shows ~q~n",
                   [Where, Line, First])
        ),
        assertion(Line == First)
    ).

:- end_tests(docs_commands).
