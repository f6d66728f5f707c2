:- module(test_pack, []).

/*  QGolog as an SWI-Prolog pack: pack.pl is complete and valid for
    SWI-Prolog's pack tools, names no placeholder, and requires the
    SWI-Prolog it is tested on; nothing at the top makes pack_install run
    a build step; `qgolog --version` prints pack.pl's version; the check
    of the SWI-Prolog version names the version needed.

    The full tier also installs a release archive (git archive, as
    `./dev release` makes it) with pack_install/2 into a fresh home and
    loads library(qgolog) and runs the installed bin/qgolog from there.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(readutil)).
:- use_module(library(process)).
:- use_module(library(filesex)).
:- use_module(library(prolog_pack)).
:- use_module(library(qgolog/pack/info)).
:- use_module(cli_capture).
:- use_module(tier).

top_dir(Top) :-
    module_property(test_pack, file(File)),
    file_directory_name(File, TestDir),
    file_directory_name(TestDir, Top).

top_file(Rel, File) :-
    top_dir(Top),
    directory_file_path(Top, Rel, File).

pack_terms(Terms) :-
    top_file('pack.pl', File),
    setup_call_cleanup(open(File, read, In),
                       read_terms(In, Terms),
                       close(In)).

read_terms(In, Terms) :-
    read_term(In, T, []),
    (   T == end_of_file
    ->  Terms = []
    ;   Terms = [T|Ts],
        read_terms(In, Ts)
    ).

%   A term SWI-Prolog's pack tools accept: a known key with arguments of
%   the declared types (prolog_pack:pack_info_term/1).
valid_pack_term(Term) :-
    compound(Term),
    compound_name_arity(Term, Name, Arity),
    compound_name_arity(Template, Name, Arity),
    prolog_pack:pack_info_term(Template),
    Template =.. [_|Types],
    Term =.. [_|Args],
    maplist(is_of_type, Types, Args).

:- begin_tests(pack_file).

test(every_term_is_valid) :-
    pack_terms(Terms),
    assertion(Terms \== []),
    forall(member(T, Terms), assertion(valid_pack_term(T))).

test(required_keys) :-
    pack_terms(Terms),
    assertion(memberchk(name(qgolog), Terms)),
    assertion(( memberchk(version(V), Terms), atom(V) )),
    assertion(( memberchk(title(Title), Terms), atom_length(Title, L), L > 10 )),
    assertion(memberchk(author(_, _), Terms)),
    assertion(memberchk(requires(prolog >= '9.0'), Terms)),
    forall(member(Key, [name, version, title]),
           ( functor(K, Key, 1),
             aggregate_all(count, member(K, Terms), N),
             assertion(N == 1) )).

test(version_is_major_minor_patch) :-
    pack_version(V),
    atomic_list_concat(Parts, '.', V),
    assertion(length(Parts, 3)),
    assertion(forall(member(P, Parts), ( atom_number(P, N), integer(N), N >= 0 ))).

test(no_placeholders) :-
    top_file('pack.pl', File),
    read_file_to_string(File, Text, []),
    string_lower(Text, Lower),
    forall(member(Bad, ["example.org", "example.com", "todo", "xxx", "your name"]),
           assertion(\+ sub_string(Lower, _, _, _, Bad))),
    pack_terms(Terms),
    forall(( member(T, Terms), memberchk(T, [home(U), download(U)]) ),
           assertion(sub_atom(U, 0, _, _, 'https://'))).

test(this_prolog_satisfies_the_requirement) :-
    pack_prolog_requirement(Need),
    assertion(Need == '9.0'),
    prolog_version_check.

test(version_comparison) :-
    assertion(prolog_version_satisfies([9,0,4], '9.0')),
    assertion(prolog_version_satisfies([9,0,0], '9.0')),
    assertion(prolog_version_satisfies([9,3,2], '9.0.4')),
    assertion(prolog_version_satisfies([10,0,0], '9.0')),
    assertion(prolog_version_satisfies([9,0,4], '9')),
    assertion(\+ prolog_version_satisfies([8,5,20], '9.0')),
    assertion(\+ prolog_version_satisfies([9,0,3], '9.0.4')),
    assertion(\+ prolog_version_satisfies([7,6,4], '9')).

test(bad_version_text, [error(type_error(version, 'nine'))]) :-
    prolog_version_satisfies([9,0,4], nine).

test(too_old_message_names_the_version, Text == "QGolog needs SWI-Prolog 9.0 or later; this is SWI-Prolog 8.5.20.") :-
    once(phrase(prolog:message(error(qgolog(prolog_version('9.0', '8.5.20')), _)), Lines)),
    Lines = [Format-Args],
    format(string(Text), Format, Args).

:- end_tests(pack_file).

:- begin_tests(pack_layout).

%   pack_install runs a build step when one of these is at the top
%   (SWI-Prolog 9.0: make, configure, cmake); QGolog has nothing to build.
test(no_build_files) :-
    forall(member(F, ['Makefile', makefile, 'GNUmakefile', configure,
                      'configure.in', 'configure.ac', 'Makefile.am',
                      'CMakeLists.txt', 'conanfile.txt', 'conanfile.py']),
           ( top_file(F, Path),
             assertion(\+ exists_file(Path)) )).

test(prolog_dir_holds_only_the_entry_point) :-
    top_file(prolog, Dir),
    directory_files(Dir, Entries0),
    subtract(Entries0, ['.', '..'], Entries1),
    msort(Entries1, Entries),
    assertion(Entries == [qgolog, 'qgolog.pl']).

test(license_is_bsd_2_clause) :-
    top_file('LICENSE', File),
    read_file_to_string(File, Text, []),
    assertion(sub_string(Text, 0, _, _, "BSD 2-Clause License")),
    top_file('README.md', Readme),
    read_file_to_string(Readme, RText, []),
    (   sub_string(RText, B, _, _, "\n## License\n")
    ->  sub_string(RText, B, _, 0, Section),
        assertion(sub_string(Section, _, _, _, "BSD-2-Clause"))
    ;   assertion(fail)                 % README.md has no License section
    ).

:- end_tests(pack_layout).

:- begin_tests(pack_version_command).

test(dash_dash_version) :-
    pack_version(V),
    format(string(Expected), "qgolog ~w~n", [V]),
    cli_run(['--version'], Status, Out),
    assertion(Status == 0),
    assertion(Out == Expected).

test(version_word) :-
    pack_version(V),
    format(string(Expected), "qgolog ~w~n", [V]),
    cli_run([version], Status, Out),
    assertion(Status == 0),
    assertion(Out == Expected).

test(version_takes_no_arguments) :-
    cli_run([version, extra], Status, Out, Err),
    assertion(Status == 2),
    assertion(Out == ""),
    assertion(sub_string(Err, _, _, _, "version takes no arguments")).

test(bin_qgolog_version) :-
    pack_version(V),
    format(string(Expected), "qgolog ~w~n", [V]),
    top_file('bin/qgolog', Bin),
    setup_call_cleanup(
        process_create(Bin, ['--version'], [stdout(pipe(Out)), process(Pid)]),
        read_string(Out, _, Text),
        close(Out)),
    process_wait(Pid, Exit),
    assertion(Exit == exit(0)),
    assertion(Text == Expected).

:- end_tests(pack_version_command).

%   The full tier: a release archive of the committed tree, installed
%   with pack_install/2 by a child swipl whose HOME is a fresh directory,
%   then used from a fresh swipl with no -p flags.

git_checkout :-
    top_file('.git', Git),
    (   exists_directory(Git)
    ;   exists_file(Git)               % a worktree
    ),
    !,
    absolute_file_name(path(git), _, [access(execute), file_errors(fail)]).

install_condition :-
    tier(full),
    git_checkout.

swipl_in_home(Home, Dir, Goal, Exit, Text) :-
    current_prolog_flag(executable, Swipl),
    format(atom(HomeVar), '~w', [Home]),
    setup_call_cleanup(
        process_create(Swipl, ['-g', Goal, '-t', halt],
                       [ cwd(Dir), environment(['HOME'=HomeVar]),
                         stdout(pipe(Out)), stderr(null), process(Pid) ]),
        read_string(Out, _, Text),
        close(Out)),
    process_wait(Pid, Exit).

:- begin_tests(pack_install, [condition(install_condition)]).

test(install_release_archive) :-
    top_dir(Top),
    pack_version(V),
    tmp_file(qgolog_pack, Tmp),
    make_directory(Tmp),
    directory_file_path(Tmp, home, Home),
    make_directory(Home),
    format(atom(Archive), '~w/qgolog-~w.tgz', [Tmp, V]),
    format(atom(Prefix), '--prefix=qgolog-~w/', [V]),
    call_cleanup(
        ( process_create(path(git), ['-C', Top, archive, '--format=tar.gz', Prefix,
                                     '-o', Archive, 'HEAD'], [process(GitPid)]),
          process_wait(GitPid, GitExit),
          assertion(GitExit == exit(0)),
          format(atom(Install), "pack_install('~w', [interactive(false)])", [Archive]),
          swipl_in_home(Home, Tmp, Install, InstallExit, _),
          assertion(InstallExit == exit(0)),
          swipl_in_home(Home, Tmp,
                        'use_module(library(qgolog)),qgolog_version(V),write(V)',
                        LoadExit, Loaded),
          assertion(LoadExit == exit(0)),
          atom_string(V, VS),
          assertion(Loaded == VS),
          format(atom(Bin), '~w/.local/share/swi-prolog/pack/qgolog/bin/qgolog', [Home]),
          setup_call_cleanup(
              process_create(Bin, ['--version'],
                             [ cwd(Tmp), environment(['HOME'=Home]),
                               stdout(pipe(Out)), process(Pid) ]),
              read_string(Out, _, Text),
              close(Out)),
          process_wait(Pid, BinExit),
          assertion(BinExit == exit(0)),
          format(string(Expected), "qgolog ~w~n", [V]),
          assertion(Text == Expected)
        ),
        delete_directory_and_contents(Tmp)).

:- end_tests(pack_install).
