:- module(test_code_rules, []).

/*  Project-wide code rules, checked on every source file under prolog/,
    test/ and bench/.

    - No yall lambda (Params>>Body) may use a variable of its clause that
      is not one of its parameters or declared free (Free/Params>>Body):
      whether such a variable is shared depends on whether library(yall)
      was loaded before the file (compiled lambdas do not share it,
      interpreted ones copy its binding), so the code would behave
      differently in the CLI and in the tests.  Declare shared variables
      with {X, Y}/[Params]>>Body, or use a helper predicate.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).

source_file_under_prolog(File) :-
    module_property(test_code_rules, file(Me)),
    file_directory_name(Me, TestDir),
    (   directory_file_path(TestDir, '../prolog', Dir)
    ;   Dir = TestDir
    ;   directory_file_path(TestDir, '../bench', Dir)
    ),
    directory_member(Dir, File, [extensions([pl]), recursive(true)]),
    file_base_name(File, Base),
    Base \== 'test_code_rules.pl'.

file_clause(File, Clause) :-
    setup_call_cleanup(open(File, read, In),
                       stream_clause(In, Clause),
                       close(In)).

stream_clause(In, Clause) :-
    repeat,
    catch(read_term(In, T, [module(test_code_rules)]), _, fail),
    (   T == end_of_file
    ->  !, fail
    ;   Clause = T
    ).

capturing_lambda(Clause, Lambda) :-
    sub_term(Lambda, Clause),
    compound(Lambda),
    Lambda = (Params >> Body),
    (   Params = Free/Ps
    ->  term_variables(Free+Ps, Local)
    ;   term_variables(Params, Local)
    ),
    term_variables(Body, BodyVars),
    exclude(member_of(Local), BodyVars, Open),
    Open \== [],
    occurrences_outside(Clause, Lambda, Open).

member_of(List, X) :- member_eq(X, List).

member_eq(X, List) :- member(Y, List), X == Y, !.

occurrences_outside(Clause, Lambda, Open) :-
    replace_subterm(Clause, Lambda, '$lambda', Outside),
    term_variables(Outside, OutVars),
    member(V, Open),
    member_eq(V, OutVars),
    !.

replace_subterm(T, S, R, R) :- T == S, !.
replace_subterm(T, _, _, T) :- \+ compound(T), !.
replace_subterm(T, S, R, T1) :-
    T =.. [F|As],
    replace_args(As, S, R, As1),
    T1 =.. [F|As1].

replace_args([], _, _, []).
replace_args([A|As], S, R, [A1|As1]) :-
    replace_subterm(A, S, R, A1),
    replace_args(As, S, R, As1).

:- begin_tests(code_rules).

test(no_capturing_lambdas) :-
    findall(File-Lambda,
            ( source_file_under_prolog(File),
              file_clause(File, Clause),
              capturing_lambda(Clause, Lambda)
            ),
            Bad),
    forall(member(F-L, Bad),
           ( numbervars(L, 0, _), format(user_error, "~w: lambda captures a variable: ~W~n", [F, L, [numbervars(true), quoted(true)]]) )),
    assertion(Bad == []).

:- end_tests(code_rules).
