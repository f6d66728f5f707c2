:- module(qgolog_cli_domain_errors,
          [ domain_runtime_error/2,     % +Error, -Located
            error_without_backtrace/2   % +Error0, -Error
          ]).

/** <module> Errors raised by a domain file's own arithmetic, located

A domain file's laws, preconditions and static predicates run inside
the engine, in a module made for the domain.  An arithmetic error there
(`V is count + N/0`, `count + lamp_on =< 9`) reaches the command line as
SWI-Prolog's bare message ("//2: Arithmetic: evaluation error ..."), with
no file or line, or with the engine's internal module names when a
backtrace is printed.

The command line catches errors with a backtrace
(catch_with_backtrace/3).  domain_runtime_error/2 looks in it for the
domain's module (it knows its file, qgolog_golog_domain:domain_source/2)
and the arithmetic goal that raised, and finds the clause of the file
that holds that goal: the goal is the clause's text with fluents replaced
by their values, so it is matched with fluents (atoms and terms in
argument places) standing for any value.  Where the engine re-throws
the error without the goal, the clauses whose arithmetic can only raise
it are named (a literal division by zero, an unknown constant in an
expression); failing that, the file alone.  The result renders as one
sentence:

    Domain file d.pl, line 34: division by zero in V is count+N/0.
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/golog/domain), [domain_source/2]).

:- multifile prolog:message//1.

%!  domain_runtime_error(+Error, -Located) is semidet.
%
%   Located is `error(qgolog(domain_runtime(File, Lines, Why, Text)), _)`
%   when Error is an arithmetic, type or instantiation error raised by
%   the clauses of a domain file, with a backtrace; Lines are the lines
%   of the file's clauses that hold the goal (possibly []), Text that
%   goal as written there (or as it was called).

domain_runtime_error(error(Formal, context(prolog_stack(Frames), _)), Located) :-
    runtime_formal(Formal, Why),
    frames_domain_file(Frames, File),
    (   frames_goal(Frames, Goal)
    ->  goal_lines(File, Goal, Lines, Text)
    ;   culprit_lines(File, Why, Lines, Text)
    ->  true
    ;   Lines = [],
        Text = unknown
    ),
    Located = error(qgolog(domain_runtime(File, Lines, Why, Text)), _).

%!  error_without_backtrace(+Error0, -Error) is det.
%
%   Error0 with the backtrace that catch_with_backtrace/3 put in its
%   context taken out again, so it prints as one sentence.

error_without_backtrace(error(Formal, context(prolog_stack(_), Msg)), error(Formal, context(_, Msg))) :-
    !.
error_without_backtrace(E, E).

runtime_formal(evaluation_error(What), evaluation(What)).
runtime_formal(type_error(evaluable, PI), not_evaluable(PI)).
runtime_formal(type_error(Type, Value), type(Type, Value)) :-
    Type \== evaluable.
runtime_formal(instantiation_error, instantiation).

%   The domain's module is the module of a frame (a clause of the
%   domain) or a term in the arguments of one (the engine passes it
%   down, e.g. in a context term); while the file is loaded, the frame
%   of qgolog_golog_domain:domain_load/2 names the file.
frames_domain_file(Frames, File) :-
    member(frame(_, _, Goal), Frames),
    nonvar(Goal),
    Goal = M0:G,
    (   M0 == qgolog_golog_domain,
        compound(G),
        compound_name_arguments(G, domain_load, [File0, _]),
        atom(File0)
    ;   (   M = M0
        ;   compound(G),
            arg(_, G, A),
            shallow_atom(A, 2, M)
        ),
        atom(M),
        current_module(M),
        catch(domain_source(M, File0), error(existence_error(procedure, _), _), fail),
        atom(File0)
    ),
    !,
    File = File0.
frames_domain_file(Frames, File) :-
    % the domain was unloaded on the way out (online --domain): the
    % engine's frames still name the file they were given
    % (an argument, or an element of the command's argument list)
    member(frame(_, _, M:G), Frames),
    atom(M),
    sub_atom(M, 0, _, _, qgolog_),
    compound(G),
    arg(_, G, Arg),
    (   File0 = Arg
    ;   is_list(Arg),
        member(File0, Arg)
    ),
    atom(File0),
    file_name_extension(_, pl, File0),
    exists_file(File0),
    !,
    File = File0.

shallow_atom(A, _, A) :-
    atom(A).
shallow_atom(T, D, A) :-
    D > 0,
    compound(T),
    D1 is D - 1,
    arg(_, T, T1),
    shallow_atom(T1, D1, A).

%   The innermost arithmetic goal.
frames_goal(Frames, Goal) :-
    member(frame(_, call(system:PI), Goal0), Frames),
    arithmetic(PI),
    nonvar(Goal0),
    !,
    strip_module(Goal0, _, Goal).

arithmetic((is)/2).
arithmetic((<)/2).
arithmetic((>)/2).
arithmetic((=<)/2).
arithmetic((>=)/2).
arithmetic((=:=)/2).
arithmetic((=\=)/2).
arithmetic(succ/2).
arithmetic(plus/3).

goal_lines(File, Goal, Lines, Text) :-
    catch(file_terms(File, Items), _, Items = []),
    findall(Line-Shown,
            ( member(item(Term, Line, Names), Items),
              sub_term(Sub, Term),
              compound(Sub),
              loose_match(Sub, Goal),
              term_text(Sub, Term, Names, Shown) ),
            Found0),
    sort(1, @<, Found0, Found),
    pairs_keys_first(Found, Lines, FirstText),
    (   FirstText == none
    ->  format(atom(Text), '~q', [Goal])
    ;   Text = FirstText
    ).

%   The goal was lost on the way (the engine re-throws some errors):
%   look for the clauses whose arithmetic can only raise this error, a
%   literal division by zero or an unknown constant in an expression.
culprit_lines(File, Why, Lines, Text) :-
    catch(file_terms(File, Items), _, Items = []),
    findall(Line-Shown,
            ( member(item(Term, Line, Names), Items),
              sub_term(Sub, Term),
              compound(Sub),
              compound_name_arity(Sub, N, A),
              arithmetic(N/A),
              culprit(Why, Sub),
              term_text(Sub, Term, Names, Shown) ),
            Found0),
    Found0 \== [],
    sort(1, @<, Found0, Found),
    pairs_keys_first(Found, Lines, Text).

culprit(evaluation(zero_divisor), Goal) :-
    sub_term(E, Goal),
    compound(E),
    E =.. [Op, _, Z],
    memberchk(Op, [/, //, mod, rem, div]),
    number(Z),
    Z =:= 0,
    !.
culprit(not_evaluable(Name/0), Goal) :-
    sub_term(E, Goal),
    E == Name,
    !.

pairs_keys_first([], [], none).
pairs_keys_first([L-T|Rest], [L|Ls], T) :-
    findall(L1, member(L1-_, Rest), Ls).

file_terms(File, Items) :-
    setup_call_cleanup(open(File, read, In),
                       read_items(In, Items),
                       close(In)).

read_items(In, Items) :-
    catch(read_term(In, T, [term_position(P), variable_names(Names),
                             syntax_errors(fail)]),
          _, fail),
    !,
    (   T == end_of_file
    ->  Items = []
    ;   stream_position_data(line_count, P, Line),
        Items = [item(T, Line, Names)|Rest],
        read_items(In, Rest)
    ).
read_items(_, []).

%   The source term S can have been called as the goal G: the same
%   shape, where S has a fluent (an atom or a term that is not
%   arithmetic) G may have its value, and S's variables match anything.
loose_match(S, _) :-
    var(S),
    !.
loose_match(_, G) :-
    var(G),
    !.
loose_match(S, G) :-
    atomic(S),
    !,
    (   S == G
    ->  true
    ;   atom(S), atomic(G)
    ).
loose_match(S, G) :-
    compound(G),
    compound_name_arity(S, N, A),
    compound_name_arity(G, N, A),
    !,
    S =.. [_|SArgs],
    G =.. [_|GArgs],
    maplist(loose_match, SArgs, GArgs).
loose_match(S, G) :-
    atomic(G),
    compound(S),
    \+ arithmetic_functor(S).

arithmetic_functor(T) :-
    compound_name_arity(T, N, A),
    functor(Head, N, A),
    current_arithmetic_function(Head),
    !.

%   The subterm as written in the file, with the file's variable names.
term_text(Sub, Term, Names, Text) :-
    copy_term(Term-Sub-Names, _-SubC-NamesC),
    maplist([Name=Var]>>(Var = '$VAR'(Name)), NamesC),
    format(atom(Text), '~W', [SubC, [quoted(true), numbervars(true), portray(false)]]).

prolog:message(error(qgolog(domain_runtime(File, Lines, Why, Text)), _)) -->
    [ 'Domain file ~w'-[File] ],
    lines(Lines),
    [ ': ' ],
    why(Why),
    (   { Text == unknown }
    ->  [ ' while evaluating one of its conditions, laws or static predicates.' ]
    ;   [ ' in ~w.'-[Text] ]
    ).

lines([]) --> [].
lines([L]) --> [ ', line ~w'-[L] ].
lines([L1, L2|Ls]) -->
    { atomic_list_concat([L1, L2|Ls], ', ', A) },
    [ ', lines ~w'-[A] ].

why(evaluation(zero_divisor)) --> !, [ 'division by zero' ].
why(evaluation(undefined)) --> !, [ 'an undefined arithmetic result' ].
why(evaluation(What)) --> [ 'arithmetic evaluation error (~w)'-[What] ].
why(not_evaluable(Name/0)) --> !,
    [ '~q is no number (a fluent whose value is no number, or an unknown constant)'-[Name] ].
why(not_evaluable(PI)) --> [ '~q is no arithmetic function'-[PI] ].
why(type(Type, Value)) --> [ '~q is not of type ~w'-[Value, Type] ].
why(instantiation) --> [ 'a variable has no value' ].
